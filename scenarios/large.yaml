name: large
description: >-
  Eight payloads in three mixed towers on six landmarks; build a red and a
  blue tower four high, with l6 left free to park on.
seed: 11

world:
  pallet: {at: [0.50, 0.00], size: [0.70, 0.60]}
  landmarks:
    - {name: l1, at: [0.38, -0.20]}
    - {name: l2, at: [0.38,  0.00]}
    - {name: l3, at: [0.38,  0.20]}
    - {name: l4, at: [0.62, -0.20]}
    - {name: l5, at: [0.62,  0.00]}
    - {name: l6, at: [0.62,  0.20]}
  payloads:
    - {name: p1, shape: box,      size: [0.025, 0.025, 0.025], color: red,  mass: 0.20}
    - {name: p2, shape: box,      size: [0.025, 0.025, 0.025], color: blue, mass: 0.20}
    - {name: p3, shape: cylinder, size: [0.025, 0.025],        color: red,  mass: 0.20}
    - {name: p4, shape: cylinder, size: [0.025, 0.025],        color: blue, mass: 0.20}
    - {name: p5, shape: box,      size: [0.025, 0.025, 0.025], color: red,  mass: 0.20}
    - {name: p6, shape: box,      size: [0.025, 0.025, 0.025], color: blue, mass: 0.20}
    - {name: p7, shape: cylinder, size: [0.025, 0.025],        color: red,  mass: 0.20}
    - {name: p8, shape: cylinder, size: [0.025, 0.025],        color: blue, mass: 0.20}

initial:
  l1: [p1, p2, p3]
  l2: [p4, p5, p6]
  l3: [p7, p8]

goal:
  towers: {l4: [p1, p5, p3, p7], l5: [p2, p6, p4, p8]}

model:
  # p7 and p8 are the top payloads of the goal towers: their grasps are harder
  success: {goTo: 0.95, grasp: {default: 0.90, p7: 0.85, p8: 0.85}, moveTo: 0.90}

controller: {max_tasks: 30}
