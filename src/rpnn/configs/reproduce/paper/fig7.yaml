# Fig. 7: trees and final paths per planner (rows) and scenario (columns).
#   rpnn reproduce fig7 --scale paper         # -> reports/fig7-paper/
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
run: 0
epsilon: 0.03
max_samples: 5000
bias: null
warmup: true
planners: [rrt-star, need-rrt-star, mpt-rrt-star, rpnn-rrt-star-paper]
