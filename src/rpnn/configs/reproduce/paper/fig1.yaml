# Fig. 1: RRT*, NEED-RRT* and RPNN-RRT* on scenario 1 (one run, its tree and path).
#   rpnn reproduce fig1 --scale paper         # -> reports/fig1-paper/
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
scenario: 1          # the median-detour narrow_gaps test problem (rpnn.evaluation.scenarios)
run: 0               # seed = run_seed(seed, "figure", scenario, run)
epsilon: 0.03
max_samples: 5000
bias: null
warmup: true
planners: [rrt-star, need-rrt-star, rpnn-rrt-star-paper]
