# Table 4 (paper §4.3) at paper scale: models trained with the `paper` training preset
# (256 px, width 64, 150 epochs; a GPU job) into
# runs/reproduce-paper/<model>/, reused once finished.
#
#   rpnn reproduce table4 --scale paper        # -> reports/table4-paper/
dataset:
  dir: data/cemp
  count: 16000
  size: 256
  seed: 0
  workers: 2
models:
  rpnn: train
  need: train
  mpt: train
train_preset: paper
seed: 0
runs: 50
epsilon: 0.03
max_samples: 5000
bias: null
warmup: true
planners:
  - rrt-star
  - need-rrt-star
  - mpt-rrt-star
  - rpnn-rrt-star-paper
  - rpnn-rrt-star        # the robust default (repair, probability map, adaptive share)
  - informed-rrt-star
  - rpnn-informed-rrt-star
  - ompl-rrt-star
  - ompl-informed-rrt-star
  - ompl-bit-star
split_problems_per_family: 100
sweep_planner: rpnn-rrt-star-paper
sweep_biases: [0.5, 0.7, 0.8, 0.9, 0.95, 1.0]
sweep_runs: 20
