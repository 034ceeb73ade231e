# The shipped v_a (models/push.pt), over the planar prior (push_prior.planar_push_prior): a
# fine-tune of the corridor-prior v_a shipped before it (the second fine-tune stage,
# experiments/train/push_finetune2.yaml) with the residual's base changed to the planar
# rollout, at that stage's learning rate and KL weight (19 min on 2 cores):
#   git show df1f883:models/push.pt > runs/push_corridor.pt
#   git show df1f883:models/push.json > runs/push_corridor.json
#   OMP_NUM_THREADS=2 msdm train push --data data/pushes_v2 --out runs/push_planar.pt \
#       --config experiments/train/push_planar.yaml
# and the weights renamed to models/push.pt (the card's weights_file with them).
data_dir: data/pushes_v2
out_file: runs/push_planar.pt
completion_weights: models/completion.pt
init_weights: runs/push_corridor.pt
prior: planar
epochs: 3
max_minutes: 0
anneal_epochs: 0
max_kl_weight: 0.3333333
validate_every: 1
base_channels: 16
levels: 3
batch_size: 8
lr: 0.0005
changed_weight: 5.0
progress: false
val_fraction: 0.2
