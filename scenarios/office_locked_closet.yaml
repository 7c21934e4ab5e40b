# The goal is inside the locked server closet: free space, but no door leads there.
scene: ../assets/scenes/office.xml
start: [8.0, 5.6, 0.0]
goal: [14.9, 3.2]
expect: no_path
