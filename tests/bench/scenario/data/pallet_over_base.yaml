# Bad scenario: the pallet covers the arm's base.
name: bad
world:
  pallet: {at: [0.40, 0.00], size: [0.90, 0.60]}
  landmarks:
    - {name: l1, at: [0.45, -0.10]}
    - {name: l2, at: [0.45,  0.10]}
  payloads:
    - {name: p1, shape: box, size: [0.025, 0.025, 0.025], color: red}
initial:
  l1: [p1]
goal:
  towers: {l2: [p1]}
tasks: ../../../../scenarios/tasks/express_pallet.golog
