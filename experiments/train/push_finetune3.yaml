# Tried and not shipped: a third fine-tune stage of v_a, six more epochs from the shipped
# weights (the second stage, experiments/train/push_finetune2.yaml, --out models/push_ft2.pt,
# shipped as models/push.pt) at the same learning rate, with the KL weight held at 1/10
# instead of 1/3 (max_kl_weight):
#   OMP_NUM_THREADS=2 msdm train push --data data/pushes_v2 --out models/push_ft3.pt \
#       --config experiments/train/push_finetune3.yaml
# 32 min on 2 cores beside other jobs. On held-out pushes the same occupancy IoU and better calibrated
# (experiments/push_model_eval_*finetuned3.json, under the git tag archive/research-log), but in episodes msdm pushed more and mapped
# worse, so it was not shipped (docs/research/pushes.md, "A third stage").
data_dir: data/pushes_v2
out_file: models/push_ft3.pt
completion_weights: models/completion.pt
init_weights: models/push.pt
epochs: 6
max_minutes: 0
anneal_epochs: 0
max_kl_weight: 0.1
validate_every: 3
base_channels: 16
levels: 3
batch_size: 8
lr: 0.0005
changed_weight: 5.0
progress: false
val_fraction: 0.2
