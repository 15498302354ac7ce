# Bad scenario: a goal tower too high for the arm near its base.
name: bad
world:
  pallet: {at: [0.50, 0.00], size: [0.70, 0.60]}
  landmarks:
    - {name: l1, at: [0.20, -0.20]}
    - {name: l2, at: [0.45,  0.10]}
  payloads:
    - {name: p1, shape: box, size: [0.025, 0.025, 0.05], color: red}
    - {name: p2, shape: box, size: [0.025, 0.025, 0.05], color: blue}
    - {name: p3, shape: box, size: [0.025, 0.025, 0.025], color: red}
initial:
  l2: [p1, p2, p3]
goal:
  towers: {l1: [p1, p2, p3]}
tasks: ../../../../scenarios/tasks/express_pallet.golog
