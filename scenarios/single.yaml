name: single
description: One payload, one move from l1 to l2.
seed: 1

world:
  pallet: {at: [0.50, 0.00], size: [0.70, 0.60]}
  landmarks:
    - {name: l1, at: [0.45, -0.10]}
    - {name: l2, at: [0.45,  0.10]}
  payloads:
    - {name: p1, shape: box, size: [0.025, 0.025, 0.025], color: red, mass: 0.20}

initial:
  l1: [p1]

goal:
  towers: {l2: [p1]}
