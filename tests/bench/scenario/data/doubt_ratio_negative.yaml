# Bad scenario: no look at all.
name: bad
seed: 3
world:
  pallet: {at: [0.50, 0.00], size: [0.70, 0.60]}
  landmarks:
    - {name: l1, at: [0.45, -0.20]}
    - {name: l2, at: [0.45,  0.00]}
    - {name: l3, at: [0.45,  0.20]}
    - {name: l4, at: [0.30,  0.10]}
  payloads:
    - {name: p1, shape: box,      size: [0.025, 0.025, 0.025], color: red,  mass: 0.20}
    - {name: p2, shape: cylinder, size: [0.025, 0.025],        color: blue, mass: 0.20}
    - {name: p3, shape: box,      size: [0.025, 0.025, 0.025], color: red,  mass: 0.20}
    - {name: p4, shape: cylinder, size: [0.025, 0.025],        color: blue, mass: 0.20}
initial:
  l1: [p1, p2]
  l2: [p3, p4]
goal:
  towers: {l3: [p1, p3], l4: [p2, p4]}
tasks: ../../../../scenarios/tasks/express_pallet.golog
model:
  success: {goTo: 0.95, grasp: 0.90, moveTo: 0.90}
  exogenous:
    after_failed_grasp:  {fall: 0.6, shift: 0.1}
    after_failed_moveTo: {fall: 0.4, slip: 0.2}
    after_failed_goTo:   {slip: 0.3}
  diagnosis: {preference: map}
injection: model
controller: {min_safety: 0.0, max_tasks: 20, max_depth: 12, max_traces: 10000, observe: after_task, doubt_ratio: -1}
vision: {cameras: [top, side], width: 640, height: 480, noise: {rgb_sigma: 0, depth_sigma: 0}}
sim: {timestep: 0.002, gravity: [0, 0, -9.81]}
