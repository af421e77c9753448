# The dataset of the seeded runs (the queue trained on it: reports/training/ablation/*/config.json)
dataset:
  dir: /work/data/cemp
