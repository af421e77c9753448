# Fig. 6: the scenarios with their true path, then NEED / MPT / RPNN predicted regions.
#   rpnn reproduce fig6 --scale paper         # -> reports/fig6-paper/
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
threshold: 0.5
