# Bad sensor model: a negative count.
bins: [0.6, 1]
isOn:
  - {says_true_if_true: 0.9, count_true: 40, says_true_if_false: 0.05, count_false: 400}
  - {says_true_if_true: 0.99, count_true: 800, says_true_if_false: 0.001, count_false: 9000}
isClear:
  - {says_true_if_true: 0.8, says_true_if_false: 0.1}
  - {says_true_if_true: 0.97, count_true: 500, says_true_if_false: 0.02, count_false: 100}
isHolding:
  - {says_true_if_true: 0.5, count_true: 0, says_true_if_false: 0.5, count_false: 0}
  - {says_true_if_true: 0.95, count_true: 30, says_true_if_false: 0.003, count_false: 600}
isEEAt:
  - {says_true_if_true: 0.7, count_true: -3, says_true_if_false: 0.2, count_false: 10}
  - {says_true_if_true: 0.9, count_true: 100, says_true_if_false: 0.01, count_false: 1000}
