# v_a fine-tuned with occupied voxels weighted 1.5 in the occupancy loss: the shipped weights
# (experiments/train/push_finetune.yaml) put many post-push voxels just under p = 0.5
# (read with p' = w p / (w p + 1 - p), the IoU of their prediction rose from 0.573 to 0.612 at
# w = 1.5, the ECE went 0.013 -> 0.017), so the loss is told that missing an occupied voxel
# costs more than a false one, as the IoU counts it.
#   OMP_NUM_THREADS=2 msdm train push --data data/pushes --out models/push_ow.pt --config experiments/train/push_occupied_weight.yaml
#   (then renamed to models/push.pt)
data_dir: data/pushes
init_weights: models/push.pt
completion_weights: models/completion.pt
epochs: 30
max_minutes: 15
base_channels: 16
levels: 3
batch_size: 8
lr: 0.001
anneal_epochs: 0
occupied_weight: 1.5
changed_weight: 5.0
progress: false
val_fraction: 0.2
