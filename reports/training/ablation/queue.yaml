# The training queue of issue #25: Tables 1-3 at `cpu` scale, three seeds per row, one
# training at a time, each resumable (`benchmarks/ablation_queue.py`).
#
# Recipe: the `cpu` preset unchanged (width 16, 128 px, soft labels, 6 epochs over the
# 12 800 training maps of the seed-0 CEMP, batch 8, Adam 1e-3, cosine restarts 2+4), so
# every row, Table 3's NEED and MPT included, trains the same way. About 35-40 min per RPNN
# run on 2 cores (the variants and baselines are cheaper: UNet 0.64x, NEED 0.84x, MPT 0.43x
# of RPNN per map), so the 30 runs below fit about 20 hours of the 2-core machine.
# Seed 0 of every row first (a complete single-seed table early), then seed 1, then seed 2.
#
# The 8 distinct rows of Tables 1 and 2 (Table 1 row 5 = Table 2 row 1, one training);
# Table 3's UNet is Table 1 row 1 and its RPNN Table 2 row 4, as in the paper.
data: data/cemp          # rpnn generate --out data/cemp --count 16000 --workers 2 --seed 0
preset: cpu
out: reports/training/ablation
seeds: [0, 1, 2]
rows:
  - {name: t1-unet, model: rpnn, variant: unet, loss: bce+dice}
  - {name: t1-conv-down, model: rpnn, variant: conv-down, loss: bce+dice}
  - {name: t1-conv-down-se5, model: rpnn, variant: conv-down-se5, loss: bce+dice}
  - {name: t1-res-conv, model: rpnn, variant: res-conv, loss: bce+dice}
  - {name: rpnn-bce+dice, model: rpnn, variant: default, loss: bce+dice}
  - {name: t2-bce+dice+purity, model: rpnn, variant: default, loss: bce+dice+purity}
  - {name: t2-wbce+dice, model: rpnn, variant: default, loss: wbce+dice}
  - {name: t2-wbce+dice+purity, model: rpnn, variant: default, loss: wbce+dice+purity}
  - {name: t3-need, model: need, variant: default, loss: hybrid}
  - {name: t3-mpt, model: mpt, variant: default, loss: mpt}
