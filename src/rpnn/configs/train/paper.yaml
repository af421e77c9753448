# Paper scale (§4.1 of the RPNN-RRT* paper): the network at the map resolution (256 px),
# base width 64, Adam with cosine annealing warm restarts, the dataset's 8:1:1 split.
# Needs a CUDA GPU (the paper used a 16 GB RTX 3080 Ti Laptop GPU).
#
# The paper gives the optimiser and the schedule's kind but no numbers: batch size,
# epochs, learning rate and the restart period below are our choices (Adam's default
# rate; T_0 = 10, T_mult = 2 restarts after epochs 10, 30 and 70, and 150 epochs end at
# the bottom of the fourth cycle).
#
#   rpnn generate --out data/cemp --count 16000 --workers 2
#   rpnn train --data data/cemp --model rpnn --preset paper --out runs/rpnn-paper
#   torchrun --standalone --nproc_per_node 4 -m rpnn.cli train ... --preset paper  # 4 GPUs
model:
  name: rpnn
  width: 64
  variant: default
loss: null          # null = hybrid (Eq. 9); mpt for --model mpt
resolution: 256
encoding: rgb
label: soft         # area-share labels at the model's resolution (issue #15); max = before
mark_radius_px: null # start/goal disk radius in input pixels; null = 1.5 % of the longer side
symmetries: false
fresh_pairs: 0.0
epochs: 150
batch_size: 16      # per process
lr: 1.0e-3
weight_decay: 0.0
t_0: 10
t_mult: 2
eta_min: 1.0e-6
seed: 0
num_workers: 4
in_memory: true
amp: true           # float16 autocast + GradScaler on CUDA
channels_last: true # channels-last weights and batches (faster convolutions)
grad_clip: null
log_every: 50
val_every: 1
device: auto
