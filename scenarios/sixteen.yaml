name: sixteen
description: >-
  Sixteen payloads, a box and a cylinder of each colour, in towers on seven
  of eight landmarks: stack the tops of l1 and l2 on the free one and rebuild
  l1 with the blue pair.
seed: 3

world:
  pallet: {at: [0.50, 0.00], size: [0.70, 0.60]}
  landmarks:
    - {name: l1, at: [0.36, -0.225]}
    - {name: l2, at: [0.36, -0.075]}
    - {name: l3, at: [0.36,  0.075]}
    - {name: l4, at: [0.36,  0.225]}
    - {name: l5, at: [0.64, -0.225]}
    - {name: l6, at: [0.64, -0.075]}
    - {name: l7, at: [0.64,  0.075]}
    - {name: l8, at: [0.64,  0.225]}
  payloads:
    - {name: p1, shape: box, size: [0.025, 0.025, 0.02], color: red, mass: 0.20}
    - {name: p2, shape: box, size: [0.025, 0.025, 0.02], color: green, mass: 0.20}
    - {name: p3, shape: box, size: [0.025, 0.025, 0.02], color: blue, mass: 0.20}
    - {name: p4, shape: box, size: [0.025, 0.025, 0.02], color: yellow, mass: 0.20}
    - {name: p5, shape: box, size: [0.025, 0.025, 0.02], color: cyan, mass: 0.20}
    - {name: p6, shape: box, size: [0.025, 0.025, 0.02], color: magenta, mass: 0.20}
    - {name: p7, shape: box, size: [0.025, 0.025, 0.02], color: orange, mass: 0.20}
    - {name: p8, shape: box, size: [0.025, 0.025, 0.02], color: white, mass: 0.20}
    - {name: p9, shape: cylinder, size: [0.025, 0.02], color: red, mass: 0.20}
    - {name: p10, shape: cylinder, size: [0.025, 0.02], color: green, mass: 0.20}
    - {name: p11, shape: cylinder, size: [0.025, 0.02], color: blue, mass: 0.20}
    - {name: p12, shape: cylinder, size: [0.025, 0.02], color: yellow, mass: 0.20}
    - {name: p13, shape: cylinder, size: [0.025, 0.02], color: cyan, mass: 0.20}
    - {name: p14, shape: cylinder, size: [0.025, 0.02], color: magenta, mass: 0.20}
    - {name: p15, shape: cylinder, size: [0.025, 0.02], color: orange, mass: 0.20}
    - {name: p16, shape: cylinder, size: [0.025, 0.02], color: white, mass: 0.20}

initial:
  l1: [p1, p8, p15]
  l2: [p2, p9, p16]
  l3: [p3, p10]
  l4: [p4, p11]
  l5: [p5, p12]
  l6: [p6, p13]
  l7: [p7, p14]
  l8: []

goal:
  towers:
    l8: [p15, p16]
    l1: [p1, p8, p3, p11]

controller: {max_tasks: 12}
