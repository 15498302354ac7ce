# Bad scenario: no sequence of the library's tasks reaches the goal. p5 must
# stand on l4 under nothing, but p2, which it carries, has nowhere to wait:
# the only other places are l4 itself and the tops of finished goal towers,
# which no task puts a payload on.
name: bad
world:
  landmarks:
    - {name: l1, at: [0.40, -0.24]}
    - {name: l2, at: [0.40, -0.08]}
    - {name: l3, at: [0.40,  0.08]}
    - {name: l4, at: [0.40,  0.24]}
  payloads:
    - {name: p1, shape: box, size: [0.025, 0.025, 0.025], color: red}
    - {name: p2, shape: box, size: [0.025, 0.025, 0.025], color: blue}
    - {name: p3, shape: box, size: [0.025, 0.025, 0.025], color: green}
    - {name: p4, shape: box, size: [0.025, 0.025, 0.025], color: yellow}
    - {name: p5, shape: box, size: [0.025, 0.025, 0.025], color: cyan}
initial: {l1: [p5, p2], l2: [p3], l3: [p4, p1]}
goal:
  towers: {l1: [p2], l2: [p3], l3: [p4, p1], l4: [p5]}
tasks: ../../../../scenarios/tasks/express_pallet.golog
