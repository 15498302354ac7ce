# Bad scenario: a goal tower puts a payload on an ellipsoid.
name: bad
world:
  pallet: {at: [0.50, 0.00], size: [0.70, 0.60]}
  landmarks:
    - {name: l1, at: [0.45, -0.10]}
    - {name: l2, at: [0.45,  0.10]}
  payloads:
    - {name: p1, shape: ellipsoid, size: [0.03, 0.025, 0.02], color: red}
    - {name: p2, shape: box,       size: [0.025, 0.025, 0.025], color: blue}
initial:
  l1: [p1]
  l2: [p2]
goal:
  towers:
    l1: [p1,
         p2]
tasks: ../../../../scenarios/tasks/express_pallet.golog
