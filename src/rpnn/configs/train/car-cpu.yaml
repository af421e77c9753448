# The car model (issue #28): RPNN at cpu scale (128 px on 128 x 128 maps, width 16) on an
# SE(2) dataset: the input is the "car" encoding (obstacles, start/goal disks with their
# headings as cos/sin, the turning radius, reverse or not: 9 channels), the label the
# footprint's swept region along Hybrid A*'s path, widened by 2 cells.
#
#   rpnn generate --out data/car --robot car --size 128 --count 8000 --seed 100 \
#       --families parking,city,floorplan,rooms --shard-size 250 --workers 2
#   rpnn train --data data/car --model rpnn --preset car-cpu --out runs/rpnn-car
#   rpnn train --data data/car --model rpnn --preset car-cpu --out runs/rpnn-car --resume
#
# cave and forest are held out (the off-distribution families of the car benchmark);
# seed 100 keeps the training maps apart from the car sets' seeds 0 and 1.
model:
  name: rpnn
  width: 16
  variant: default
  in_channels: 9    # the "car" encoding
loss: null          # null = hybrid (Eq. 9)
resolution: 128
encoding: car
label: soft
symmetries: true    # rotations/flips turn the headings with the map (Dubins/RS are symmetric)
mark_radius_px: 3.0 # a wider disk than the point model's 1.9 px carries the heading further
fresh_pairs: 0.0    # fresh pairs would need a Hybrid A* label per draw
epochs: 12          # cycles of 4 and 8 epochs: the bottoms are epochs 4 and 12
batch_size: 8
lr: 1.0e-3
weight_decay: 0.0
t_0: 4
t_mult: 2
eta_min: 1.0e-6
seed: 0
num_workers: 0
in_memory: true
amp: true
channels_last: true
grad_clip: null
log_every: 50
val_every: 1
device: auto
