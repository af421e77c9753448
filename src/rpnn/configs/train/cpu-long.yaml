# CPU scale, trained longer (issue #12, item 4): the `cpu` preset's network (RPNN at
# 128 px on 256 x 256 maps, width 16, so the same inference cost) on CEMP only, with the
# `general` preset's recipe: soft labels, the eight grid symmetries, fresh start/goal
# pairs for a tenth of the maps per epoch, and 14 epochs (a third cosine cycle of 8).
#
#   rpnn generate --out data/cemp --count 16000 --workers 2
#   rpnn train --data data/cemp --model rpnn --preset cpu-long --out runs/rpnn-cpu-long
#   rpnn train --data data/cemp --model rpnn --preset cpu-long --out runs/rpnn-cpu-long --resume
#
# About 6 min per epoch on 2 cores (12 800 training maps), 85 min in all: stop it any time
# and continue with --resume. Width 32 or 256 px input would cost 2.2x or 2.8x the network
# time of `cpu` (BENCHMARKS.md, "Region-model inference latency"): about 5.7 or 7.4 ms on the
# default backend, past the 5 ms budget of a 256 x 256 map.
model:
  name: rpnn
  width: 16
  variant: default
loss: null          # null = hybrid (Eq. 9); mpt for --model mpt
resolution: 128
encoding: rgb
label: soft         # area-share labels at the model's resolution (issue #15); max = before
mark_radius_px: null # start/goal disk radius in input pixels; null = 1.5 % of the longer side
symmetries: true    # a random rotation/flip per map and epoch
fresh_pairs: 0.1    # a tenth of the maps get a fresh start/goal pair each epoch (~1 ms each)
epochs: 14          # cycles of 2, 4, 8 epochs: the bottoms are epochs 2, 6, 14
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
