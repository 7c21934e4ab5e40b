# A basket the map does not show closes the kitchen-to-study doorway. The robot sees it,
# replans on the live costmap and takes the other way round the apartment: through the
# living room, the bedroom and the bedroom-to-study door.
scene: ../assets/scenes/apartment_blocked_study_door.xml
start: [9.4, 4.0, 1.5708]
goal: [10.6, 6.2]
limits: {time: 150}
expect: reached
