# The general model (issue #12): RPNN at cpu scale (128 px on 256 x 256 maps, width 16)
# trained on every map family, CEMP's seven and the general six, with augmentation:
#
#   rpnn generate --out data/general --families all --count 20800 --seed 1 --workers 2
#   (seed 1: seed 0 would repeat some maps of the CEMP dataset, whose test split scores it)
#   rpnn train --data data/general --model rpnn --preset general --out runs/rpnn-general
#   rpnn train --data data/general --model rpnn --preset general --out runs/rpnn-general --resume
#
# Longer than one sitting on 2 cores (an epoch of 16 640 maps is about 6-9 min): stop it
# any time and continue with --resume; the best checkpoint so far is always usable.
model:
  name: rpnn
  width: 16
  variant: default
loss: null          # null = hybrid (Eq. 9); mpt for --model mpt
resolution: 128
encoding: rgb
label: soft         # area-share labels at the model's resolution (issue #15); max = before
symmetries: true    # a random rotation/flip per map and epoch
mark_radius_px: null # start/goal disk radius in input pixels; null = 1.5 % of the longer side
fresh_pairs: 0.1    # a tenth of the maps get a fresh start/goal pair each epoch (the oracle
                    # takes ~80 ms on the densest general maps, so more slows training)
epochs: 30          # cycles of 2, 4, 8, 16 epochs: the bottoms are epochs 2, 6, 14, 30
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
