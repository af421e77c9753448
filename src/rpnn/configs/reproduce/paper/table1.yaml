# Table 1 (paper §4.2): structure ablation. Each RPNN variant of Table 1 trained with the
# BCE + Dice loss (preset bce+dice), then evaluated on the test split.
#
#   rpnn reproduce table1 --scale paper       # -> reports/table1-paper/
#
# Training: a GPU job per row (paper preset: 150 epochs),
# into runs/reproduce-paper/table1-<row>/ (reused when finished, resumed when interrupted);
# row 5 into runs/reproduce-paper/rpnn-bce+dice/, shared with Table 2's row 1.
dataset:
  dir: data/cemp
  count: 16000
  size: 256
  seed: 0
  workers: 2
train_preset: paper
train_overrides: {}
rows:
  - {name: unet, variant: unet, loss: bce+dice}
  - {name: conv-down, variant: conv-down, loss: bce+dice}
  - {name: conv-down-se5, variant: conv-down-se5, loss: bce+dice}
  - {name: res-conv, variant: res-conv, loss: bce+dice}
  # Row 5 is the paper's RPNN and the same model as Table 2's row 1 (both 88.24 %):
  # the full RPNN (deep supervision included) with BCE + Dice, trained once for both
  # tables in the shared run directory rpnn-bce+dice. Rows 1-4 have no side outputs.
  - {name: se-res-conv, variant: default, loss: bce+dice, run: rpnn-bce+dice}
split: test
batch: 16
limit: null
threshold: 0.5
