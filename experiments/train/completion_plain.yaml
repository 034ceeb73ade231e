# The plain twin (models/completion_plain.pt):
#   OMP_NUM_THREADS=1 msdm train completion --plain --data data/maps --out models/completion_plain.pt --config experiments/train/completion_plain.yaml
epochs: 60
max_minutes: 45
base_channels: 16
levels: 3
batch_size: 8
lr: 0.003
progress: false
