# Table 3 (paper §4.2): region prediction of UNet, NEED, MPT and RPNN on the test split.
#
#   rpnn reproduce table3 --scale cpu       # -> reports/table3-cpu/
#
# Seeded (issue #25): every model under one recipe (the cpu preset, 6 epochs), three
# seeds each, trained by the training queue (reports/training/ablation/queue.yaml,
# `python benchmarks/ablation_queue.py run`) into reports/training/ablation/<run>-s<seed>/;
# this experiment only reads the finished runs (train_missing: false) and lists the
# others as missing. As in the paper, UNet is Table 1's row 1 (run t1-unet) and RPNN
# Table 2's last row (run t2-wbce+dice+purity). MPT's region is a union of patches, which
# caps its Dice near 65 % under our protocol (see the report).
dataset:
  dir: data/cemp
  count: 16000
  size: 256
  seed: 0
  workers: 2
# Beside the seeded rows, for comparison: the bundled RPNN (the longer cpu-long recipe).
models:
  rpnn: bundled
train_preset: cpu
train_overrides: {}
runs_dir: reports/training/ablation
seeds: [0, 1, 2]
train_missing: false
train_command: python benchmarks/ablation_queue.py run
rows:
  # the paper's UNet (76.14) is Table 1's row 1: BCE + Dice
  - {name: unet, model: rpnn, variant: unet, loss: bce+dice, run: t1-unet}
  - {name: need, model: need, variant: default, loss: hybrid, run: t3-need}
  - {name: mpt, model: mpt, variant: default, loss: mpt, run: t3-mpt}
  # the paper's RPNN (88.90) is Table 2's row 4: the hybrid loss of Eq. 9
  - {name: rpnn, model: rpnn, variant: default, loss: wbce+dice+purity, run: t2-wbce+dice+purity}
split: test
batch: 16
limit: null          # evaluate every test map (1 599)
threshold: 0.5
