# Table 1 (paper §4.2): structure ablation. Each RPNN variant of Table 1 trained with the
# BCE + Dice loss, three seeds per row, then evaluated on the test split.
#
#   rpnn reproduce table1 --scale cpu       # -> reports/table1-cpu/
#
# Seeded (issue #25): the runs are trained by the training queue
# (reports/training/ablation/queue.yaml, `python benchmarks/ablation_queue.py run`), one
# at a time, into reports/training/ablation/<run>-s<seed>/; this experiment only reads
# the finished ones (train_missing: false) and lists the others as missing, so rerun it
# as more seeds finish. Row 5 is the queue's rpnn-bce+dice, shared with Table 2's row 1.
dataset:
  dir: data/cemp
  count: 16000
  size: 256
  seed: 0
  workers: 2
train_preset: cpu
train_overrides: {}
runs_dir: reports/training/ablation
seeds: [0, 1, 2]
train_missing: false
train_command: python benchmarks/ablation_queue.py run
rows:
  - {name: unet, variant: unet, loss: bce+dice, run: t1-unet}
  - {name: conv-down, variant: conv-down, loss: bce+dice, run: t1-conv-down}
  - {name: conv-down-se5, variant: conv-down-se5, loss: bce+dice, run: t1-conv-down-se5}
  - {name: res-conv, variant: res-conv, loss: bce+dice, run: t1-res-conv}
  # Row 5 is the paper's RPNN and the same model as Table 2's row 1 (both 88.24 %):
  # the full RPNN (deep supervision included) with BCE + Dice, trained once for both
  # tables in the shared run directory rpnn-bce+dice. Rows 1-4 have no side outputs.
  - {name: se-res-conv, variant: default, loss: bce+dice, run: rpnn-bce+dice}
split: test
batch: 16
limit: null
threshold: 0.5
