# The shipped v_a (models/push.pt), third fine-tune stage: six more epochs from the second
# stage's weights (experiments/train/push_finetune2.yaml, --out models/push_ft2.pt) at its
# learning rate, with the KL weight held at 1/10 instead of 1/3 (max_kl_weight):
#   OMP_NUM_THREADS=2 msdm train push --data data/pushes_v2 --out models/push_ft3.pt \
#       --config experiments/train/push_finetune3.yaml
# and the weights renamed to models/push.pt (the card's weights_file with them); 32 min on 2
# cores beside other jobs. Against the second stage: the same occupancy IoU, better
# calibrated in occupancy and semantics (experiments/pushes.md, "Retraining v_a").
data_dir: data/pushes_v2
out_file: models/push_ft3.pt
completion_weights: models/completion.pt
init_weights: models/push_ft2.pt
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
