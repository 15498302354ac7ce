name: thirty_two
description: >-
  Thirty-two payloads in towers on seven of eight landmarks: boxes and
  cylinders in twelve hues, a sphere on top of each tower. Move l1's sphere
  to the free landmark, then l2's onto l1's tower.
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
    - {name: p2, shape: box, size: [0.025, 0.025, 0.02], color: orange, mass: 0.20}
    - {name: p3, shape: box, size: [0.025, 0.025, 0.02], color: yellow, mass: 0.20}
    - {name: p4, shape: box, size: [0.025, 0.025, 0.02], color: [0.5, 1, 0], mass: 0.20}
    - {name: p5, shape: box, size: [0.025, 0.025, 0.02], color: green, mass: 0.20}
    - {name: p6, shape: box, size: [0.025, 0.025, 0.02], color: [0, 1, 0.5], mass: 0.20}
    - {name: p7, shape: box, size: [0.025, 0.025, 0.02], color: cyan, mass: 0.20}
    - {name: p8, shape: box, size: [0.025, 0.025, 0.02], color: [0, 0.5, 1], mass: 0.20}
    - {name: p9, shape: box, size: [0.025, 0.025, 0.02], color: blue, mass: 0.20}
    - {name: p10, shape: box, size: [0.025, 0.025, 0.02], color: [0.5, 0, 1], mass: 0.20}
    - {name: p11, shape: box, size: [0.025, 0.025, 0.02], color: magenta, mass: 0.20}
    - {name: p12, shape: box, size: [0.025, 0.025, 0.02], color: [1, 0, 0.5], mass: 0.20}
    - {name: p13, shape: cylinder, size: [0.025, 0.02], color: red, mass: 0.20}
    - {name: p14, shape: cylinder, size: [0.025, 0.02], color: orange, mass: 0.20}
    - {name: p15, shape: cylinder, size: [0.025, 0.02], color: yellow, mass: 0.20}
    - {name: p16, shape: cylinder, size: [0.025, 0.02], color: [0.5, 1, 0], mass: 0.20}
    - {name: p17, shape: cylinder, size: [0.025, 0.02], color: green, mass: 0.20}
    - {name: p18, shape: cylinder, size: [0.025, 0.02], color: [0, 1, 0.5], mass: 0.20}
    - {name: p19, shape: cylinder, size: [0.025, 0.02], color: cyan, mass: 0.20}
    - {name: p20, shape: cylinder, size: [0.025, 0.02], color: [0, 0.5, 1], mass: 0.20}
    - {name: p21, shape: cylinder, size: [0.025, 0.02], color: blue, mass: 0.20}
    - {name: p22, shape: cylinder, size: [0.025, 0.02], color: [0.5, 0, 1], mass: 0.20}
    - {name: p23, shape: cylinder, size: [0.025, 0.02], color: magenta, mass: 0.20}
    - {name: p24, shape: cylinder, size: [0.025, 0.02], color: [1, 0, 0.5], mass: 0.20}
    - {name: p25, shape: box, size: [0.025, 0.025, 0.02], color: white, mass: 0.20}
    - {name: p26, shape: sphere, size: [0.022], color: red, mass: 0.20}
    - {name: p27, shape: sphere, size: [0.022], color: yellow, mass: 0.20}
    - {name: p28, shape: sphere, size: [0.022], color: green, mass: 0.20}
    - {name: p29, shape: sphere, size: [0.022], color: cyan, mass: 0.20}
    - {name: p30, shape: sphere, size: [0.022], color: blue, mass: 0.20}
    - {name: p31, shape: sphere, size: [0.022], color: magenta, mass: 0.20}
    - {name: p32, shape: sphere, size: [0.022], color: white, mass: 0.20}

initial:
  l1: [p1, p2, p3, p4, p26]
  l2: [p5, p6, p7, p8, p27]
  l3: [p9, p10, p11, p12, p28]
  l4: [p13, p14, p15, p16, p29]
  l5: [p17, p18, p19, p30]
  l6: [p20, p21, p22, p31]
  l7: [p23, p24, p25, p32]
  l8: []

goal:
  towers:
    l8: [p26]
    l1: [p1, p2, p3, p4, p27]

controller: {max_tasks: 12}
