# Bad scenario: no sequence of the library's tasks reaches the goal: every
# landmark is taken, and p3 (on p5, where p4 belongs) has nowhere to go.
name: bad
world:
  landmarks:
    - {name: l1, at: [0.40, -0.20]}
    - {name: l2, at: [0.40,  0.00]}
    - {name: l3, at: [0.40,  0.20]}
  payloads:
    - {name: p1, shape: box, size: [0.025, 0.025, 0.025], color: red}
    - {name: p2, shape: box, size: [0.025, 0.025, 0.025], color: blue}
    - {name: p3, shape: box, size: [0.025, 0.025, 0.025], color: green}
    - {name: p4, shape: box, size: [0.025, 0.025, 0.025], color: yellow}
    - {name: p5, shape: box, size: [0.025, 0.025, 0.025], color: cyan}
initial: {l3: [p1, p4], l2: [p5, p3], l1: [p2]}
goal:
  towers: {l2: [p5, p4, p1], l3: [p2, p3]}
tasks: ../../../../scenarios/tasks/express_pallet.golog
