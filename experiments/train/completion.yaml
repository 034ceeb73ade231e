# v_o (models/completion.pt): msdm generate maps --scenes 400 --out data/maps, then
#   OMP_NUM_THREADS=1 msdm train completion --data data/maps --out models/completion.pt --config experiments/train/completion.yaml
epochs: 60
max_minutes: 45
base_channels: 16
levels: 3
batch_size: 8
lr: 0.003
progress: false
evidence_residual: log
