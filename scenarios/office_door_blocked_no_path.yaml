# Boxes the map does not show fill the only door of the north-west office. The robot sees
# them, finds no other path, runs its recovery behaviours (clear, wait, spin, back up) and
# ends no_path, without touching the boxes.
scene: ../assets/scenes/office_blocked_door.xml
start: [1.2, 8.8, -1.5708]
goal: [10.0, 1.8]
limits: {time: 150}
expect: no_path
