# CPU scale: RPNN with the network at 128 px on 256 x 256 maps, width 16, trained on
# 2 CPU cores in about an hour. Recommended data: the paper-size CEMP,
#
#   rpnn generate --out data/cemp --count 16000 --workers 2     # ~25 s; 12800/1600/1600
#   rpnn train --data data/cemp --model rpnn --out runs/rpnn-cpu  # --preset cpu is the default
#
# Measured (rpnn 0.1.0, torch 2.13 CPU, 2 threads, 2-core VM, load ~1-1.7, batch 8):
# one epoch over a 2 000-map CEMP (1 600 train + 200 val maps) took 63.3 s, i.e.
# 39.5 ms per training map including its share of validation (val:train = 1:8 as in
# the 8:1:1 split). 16 000 maps x 6 epochs = 12 800 x 6 x 39.5 ms ~ 51 min (+ start-up);
# budget ~60 min on a machine with other light load. Batch 16 was slower per map
# (55.8 vs 47.9 ms in a 160-map comparison), so batch 8. Same preset, same data,
# relative cost per map: unet 0.64x, need 0.84x, mpt 0.43x of rpnn.
# Schedule: cosine warm restarts with T_0 = 2, T_mult = 2 -> cycles of 2 and 4 epochs;
# 6 epochs end at the bottom of the second cycle. Smaller data: keep epochs x maps
# about 77 000 (e.g. 4 000 maps -> --epochs 24 with t_0 8 in a custom .yaml).
model:
  name: rpnn
  width: 16
  variant: default
loss: null          # null = hybrid (Eq. 9); mpt for --model mpt
resolution: 128
encoding: rgb
label: soft         # area-share labels at the model's resolution (issue #15); max = before
mark_radius_px: null # start/goal disk radius in input pixels; null = 1.5 % of the longer side
symmetries: false
fresh_pairs: 0.0
epochs: 6
batch_size: 8
lr: 1.0e-3
weight_decay: 0.0
t_0: 2
t_mult: 2
eta_min: 1.0e-6
seed: 0
num_workers: 0      # data loading costs ~0.7 ms per map at 128 px: no workers needed
in_memory: true     # 16 000 maps ~ 260 MB
amp: true           # float16 on CUDA; bfloat16 on a CPU with AVX-512 BF16 or AMX, else float32
channels_last: true # channels-last weights and batches (faster convolutions)
grad_clip: null
log_every: 50
val_every: 1
device: auto
