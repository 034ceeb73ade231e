# The shipped v_a (models/push.pt), second fine-tune stage: six more epochs from the first
# stage's weights (experiments/train/push_finetune.yaml, --out models/push_ft.pt), at half its
# learning rate and the KL weight held at 1/3 from the start (max_kl_weight; anneal_epochs 0):
#   OMP_NUM_THREADS=2 msdm train push --data data/pushes_v2 --out models/push_ft2.pt \
#       --config experiments/train/push_finetune2.yaml
# and the weights renamed to models/push.pt (the card's weights_file with them); 33 min on 2
# cores beside an evaluation batch (about 4.6 min an epoch alone).
data_dir: data/pushes_v2
out_file: models/push_ft2.pt
completion_weights: models/completion.pt
init_weights: models/push_ft.pt
epochs: 6
max_minutes: 0
anneal_epochs: 0
max_kl_weight: 0.3333333
validate_every: 3
base_channels: 16
levels: 3
batch_size: 8
lr: 0.0005
changed_weight: 5.0
progress: false
val_fraction: 0.2
