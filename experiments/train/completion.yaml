# v_o (models/completion.pt), stage 1 of 2: from a seeded random start, sequences of 1-10
# views, the semantic loss's KL term on misleading evidence at a tenth of the occupancy
# loss's (README, "Training v_o within the hour"). After
# msdm generate maps --scenes 400 --out data/maps:
#   OMP_NUM_THREADS=2 msdm train completion --data data/maps --out runs/vo12/stage1.pt \
#       --config experiments/train/completion.yaml
# (23 epochs, 39.2 min), then stage 2, experiments/train/completion_long.yaml. Each stage
# stops after the epoch that passes its limit.
data_dir: data/maps
out_file: runs/vo12/stage1.pt
epochs: 60
max_minutes: 38
base_channels: 16
levels: 3
batch_size: 8
lr: 0.003
progress: false
evidence_residual: log
semantic_kl_weight: 0.1
