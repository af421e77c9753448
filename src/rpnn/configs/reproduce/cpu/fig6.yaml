# Fig. 6: the scenarios with their true path, then NEED / MPT / RPNN predicted regions.
#   rpnn reproduce fig6 --scale cpu         # -> reports/fig6-cpu/
dataset:
  dir: data/cemp
  count: 16000
  size: 256
  seed: 0
  workers: 2
models:
  rpnn: bundled
  need: bundled
  mpt: bundled

threshold: 0.5
