# Table 2 (paper §4.2): loss ablation. The full RPNN (variant default, with deep
# supervision) trained with each loss of Table 2, three seeds per row, then evaluated on
# the test split.
#
#   rpnn reproduce table2 --scale cpu       # -> reports/table2-cpu/
#
# Seeded (issue #25): the runs are trained by the training queue
# (reports/training/ablation/queue.yaml, `python benchmarks/ablation_queue.py run`), one
# at a time, into reports/training/ablation/<run>-s<seed>/; this experiment only reads
# the finished ones (train_missing: false) and lists the others as missing, so rerun it
# as more seeds finish. Row 1 is the queue's rpnn-bce+dice, shared with Table 1's row 5.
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
  # Row 1 is the same model as Table 1's row 5 (both 88.24 %): one training, shared.
  - {name: bce+dice, variant: default, loss: bce+dice, run: rpnn-bce+dice}
  - {name: bce+dice+purity, variant: default, loss: bce+dice+purity, run: t2-bce+dice+purity}
  - {name: wbce+dice, variant: default, loss: wbce+dice, run: t2-wbce+dice}
  - {name: wbce+dice+purity, variant: default, loss: wbce+dice+purity, run: t2-wbce+dice+purity}
split: test
batch: 16
limit: null
threshold: 0.5
