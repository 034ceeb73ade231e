# v_o of the authors' world, stage 2 of 2: stage 1's weights, then sequences of 5-10 views at a
# third of the learning rate, KL unannealed (as experiments/train/completion_long.yaml):
#   OMP_NUM_THREADS=2 msdm train completion --data data/authors_maps \
#       --out runs/authors/stage2.pt --config experiments/train/authors/completion_long.yaml
# then the semantic evidence scale fitted on the validation scenes (1.5; the occupancy scale
# stays 1, docs/research/completion.md, "An occupancy evidence scale in the authors' world"):
#   python experiments/fit_evidence_scales.py --weights runs/authors/stage2.pt \
#       --out models/authors/completion.pt --occupancy-scales 1
init_weights: runs/authors/stage1.pt
data_dir: data/authors_maps
out_file: runs/authors/stage2.pt
epochs: 12
max_minutes: 30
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
