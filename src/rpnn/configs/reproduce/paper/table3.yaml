# Table 3 (paper §4.2): region prediction of UNet, NEED, MPT and RPNN on the test split.
#
#   rpnn reproduce table3 --scale paper       # -> reports/table3-paper/
# Paper scale: every model trained with the paper preset (train/paper.yaml, 256 px,
# width 64, 150 epochs; a GPU job) into runs/reproduce-paper/<model>/, reused once finished.
dataset:
  dir: data/cemp
  count: 16000
  size: 256
  seed: 0
  workers: 2
models:
  # the paper's UNet (76.14) is Table 1's row 1: BCE + Dice (the report checks the
  # checkpoint's recorded loss against this)
  unet: {checkpoint: train, loss: bce+dice}
  need: train
  mpt: train
  rpnn: train
train_preset: paper
split: test
batch: 16
limit: null          # evaluate every test map (1 599)
threshold: 0.5
