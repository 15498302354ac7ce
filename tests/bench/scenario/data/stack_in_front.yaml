# Bad scenario: a tower too high for the arm to reach over it to the
# landmark behind.
name: bad
world:
  pallet: {at: [0.50, 0.00], size: [0.70, 0.60]}
  landmarks:
    - {name: l1, at: [0.45, 0.00]}
    - {name: l2, at: [0.65, 0.00]}
  payloads:
    - {name: p1, shape: box, size: [0.025, 0.025, 0.025], color: red}
    - {name: p2, shape: box, size: [0.025, 0.025, 0.025], color: blue}
    - {name: p3, shape: box, size: [0.025, 0.025, 0.025], color: red}
    - {name: p4, shape: box, size: [0.025, 0.025, 0.025], color: blue}
    - {name: p5, shape: box, size: [0.025, 0.025, 0.025], color: red}
initial:
  l1: [p1, p2, p3, p4, p5]
goal:
  towers: {l2: [p5, p4, p3, p2, p1]}
tasks: ../../../../scenarios/tasks/express_pallet.golog
