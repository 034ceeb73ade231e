# v_a (models/push.pt): msdm generate pushes --scenes 600 --out data/pushes (465 were done
# when training started), then
#   OMP_NUM_THREADS=1 msdm train push --data data/pushes --out models/push.pt --config experiments/train/push.yaml
data_dir: data/pushes
out_file: models/push.pt
completion_weights: models/completion.pt
epochs: 80
max_minutes: 30
base_channels: 16
levels: 3
batch_size: 8
lr: 0.003
changed_weight: 5.0
progress: false
val_fraction: 0.2
