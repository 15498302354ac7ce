# A goal beyond max_tasks: the reach warning names the goal's line, which the dump moves.
name: express_pallet
description: >-
  The paper's express pallet: six payloads, red and blue, boxes and
  cylinders, in two mixed towers; sort them into one tower per colour.
seed: 7

world:
  pallet: {at: [0.50, 0.00], size: [0.70, 0.60]}
  landmarks:
    - {name: l1, at: [0.40, -0.20]}
    - {name: l2, at: [0.40,  0.00]}
    - {name: l3, at: [0.40,  0.20]}
    - {name: l4, at: [0.60, -0.10]}
    - {name: l5, at: [0.60,  0.10]}
  payloads:
    - {name: p1, shape: box,      size: [0.025, 0.025, 0.025], color: red,  mass: 0.20}
    - {name: p2, shape: cylinder, size: [0.025, 0.025],        color: blue, mass: 0.20}
    - {name: p3, shape: cylinder, size: [0.025, 0.025],        color: red,  mass: 0.20}
    - {name: p4, shape: box,      size: [0.025, 0.025, 0.025], color: blue, mass: 0.20}
    - {name: p5, shape: box,      size: [0.025, 0.025, 0.025], color: red,  mass: 0.20}
    - {name: p6, shape: cylinder, size: [0.025, 0.025],        color: blue, mass: 0.20}

initial:                  # two bad towers, bottom first
  l1: [p1, p2, p3]
  l2: [p4, p5, p6]

goal:                     # one tower per colour, on landmarks free at the start (l5 stays free)
  towers: {l3: [p3, p1, p5], l4: [p4, p6, p2]}

tasks: tasks/express_pallet.golog

model:
  success: {goTo: 0.95, grasp: 0.90, moveTo: 0.90}
  exogenous:
    after_failed_grasp:  {fall: 0.6, shift: 0.1}
    after_failed_moveTo: {fall: 0.4, slip: 0.2}
    after_failed_goTo:   {slip: 0.3}
  diagnosis: {preference: map}

injection: model
controller: {max_tasks: 1}
