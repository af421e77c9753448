# Table 4 (paper §4.3) at CPU scale: planning with the bundled cpu-scale models.
#
#   rpnn reproduce table4 --scale cpu          # -> reports/table4-cpu/
#
# Dataset: the CEMP the bundled models were trained on (its test split is unseen):
#   rpnn generate --out data/cemp --count 16000 --workers 2 --seed 0
# generated here if data/cemp has no manifest.
dataset:
  dir: data/cemp
  count: 16000
  size: 256
  seed: 0
  workers: 2
models:              # bundled = rpnn.weights; or a .safetensors path / run dir; or train
  rpnn: bundled
  need: bundled
  mpt: bundled
seed: 0              # run seeds: SeedSequence(seed) children per part x scenario x run
runs: 50             # independent runs per scenario and planner (paper: 50)
epsilon: 0.03        # stop at cost <= 1.03 c* ...
max_samples: 5000    # ... or after 5 000 samples (paper §4.3)
bias: null           # b_h of the region planners; null = rpnn.planning.DEFAULT_BIAS (0.9)
warmup: true
planners:            # the paper's four (rpnn-rrt-star-paper = its RPNN-RRT*), then beyond it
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
split_problems_per_family: 30   # second part: 7 x 30 = 210 test problems, 1 run each
sweep_planner: rpnn-rrt-star-paper
sweep_biases: [0.5, 0.7, 0.8, 0.9, 0.95, 1.0]
sweep_runs: 20
