# The shipped v_a (models/push.pt), first fine-tune stage: the v_a trained by
# experiments/train/push.yaml (the one shipped at commit cd5aeae), fine-tuned on the shipped
# v_o's pre-push beliefs:
#   git show cd5aeae:models/push.pt > runs/push_v3.pt
#   git show cd5aeae:models/push.json > runs/push_v3.json
#   OMP_NUM_THREADS=2 msdm train push --data data/pushes_v2 --out models/push_ft.pt \
#       --config experiments/train/push_finetune.yaml
# 13.8 min on 2 cores; the second stage is experiments/train/push_finetune2.yaml. Three epochs
# with the KL weight annealed over six, so it ends at 1/3 (0, 1/6, 1/3): at full weight the
# KL term pulls occupancy evidence below what the 0.5 threshold of IoU rewards (README,
# "Retraining v_a on the shipped v_o's beliefs").
data_dir: data/pushes_v2
out_file: models/push_ft.pt
completion_weights: models/completion.pt
init_weights: runs/push_v3.pt
epochs: 3
max_minutes: 0
anneal_epochs: 6
validate_every: 3
base_channels: 16
levels: 3
batch_size: 8
lr: 0.001
changed_weight: 5.0
progress: false
val_fraction: 0.2
