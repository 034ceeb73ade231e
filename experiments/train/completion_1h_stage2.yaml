# A one-hour v_o, tried on 2026-12-14 and not shipped (README, "Training v_o within the
# hour"), stage 2 of 2: the weights of experiments/train/completion_1h_stage1.yaml, then
# sequences of 5-10 views only, at a third of the learning rate, KL unannealed:
#   OMP_NUM_THREADS=2 msdm train completion --data data/maps --out runs/vo12/stage2.pt \
#       --config experiments/train/completion_1h_stage2.yaml
# (3 epochs, 14.1 min; 53.9 min in all), then the semantic evidence scale fitted on the
# validation scenes (2.0):
#   python experiments/fit_semantic_scale.py --weights runs/vo12/stage2.pt \
#       --out runs/vo12/final.pt --scales 1,1.25,1.5,2,2.5,3
init_weights: runs/vo12/stage1.pt
data_dir: data/maps
out_file: runs/vo12/stage2.pt
epochs: 6
max_minutes: 13
base_channels: 16
levels: 3
batch_size: 8
lr: 0.001
anneal_epochs: 0
min_views: 5
max_views: 10
progress: false
evidence_residual: log
semantic_kl_weight: 0.1
