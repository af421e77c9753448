# Table 2 (paper §4.2): loss ablation. The full RPNN (variant default, with deep
# supervision) trained with each loss of Table 2, then evaluated on the test split.
#
#   rpnn reproduce table2 --scale paper       # -> reports/table2-paper/
#
# Training: a GPU job per row (paper preset: 150 epochs),
# into runs/reproduce-paper/table2-<row>/ (reused when finished, resumed when interrupted);
# row 1 into runs/reproduce-paper/rpnn-bce+dice/, shared with Table 1's row 5.
dataset:
  dir: data/cemp
  count: 16000
  size: 256
  seed: 0
  workers: 2
train_preset: paper
train_overrides: {}
rows:
  # Row 1 is the same model as Table 1's row 5 (both 88.24 %): one training, shared.
  - {name: bce+dice, variant: default, loss: bce+dice, run: rpnn-bce+dice}
  - {name: bce+dice+purity, variant: default, loss: bce+dice+purity}
  - {name: wbce+dice, variant: default, loss: wbce+dice}
  - {name: wbce+dice+purity, variant: default, loss: wbce+dice+purity}
split: test
batch: 16
limit: null
threshold: 0.5
