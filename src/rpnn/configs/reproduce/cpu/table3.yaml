# Table 3 (paper §4.2): region prediction of UNet, NEED, MPT and RPNN on the test split.
#
#   rpnn reproduce table3 --scale cpu       # -> reports/table3-cpu/
# CPU scale: the bundled cpu-scale checkpoints (rpnn.weights); a model without bundled
# weights yet is skipped and named in the report (give a path, or `train`, instead).
dataset:
  dir: data/cemp
  count: 16000
  size: 256
  seed: 0
  workers: 2
models:
  # the paper's UNet (76.14) is Table 1's row 1: BCE + Dice (the report checks the
  # checkpoint's recorded loss against this)
  unet: {checkpoint: bundled, loss: bce+dice}
  need: bundled
  mpt: bundled
  rpnn: bundled
train_preset: cpu
split: test
batch: 16
limit: null          # evaluate every test map (1 599)
threshold: 0.5
