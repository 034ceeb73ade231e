# v_a over the planar prior (push_prior.planar_push_prior): a fine-tune of the corridor-prior
# v_a shipped before it (models/push.pt at commit df1f883, the second fine-tune stage) with the
# residual's base changed to the planar rollout, at that stage's learning rate and KL weight:
#   OMP_NUM_THREADS=2 msdm train push --data data/pushes_v2 --out runs/push_planar.pt \
#       --config experiments/train/push_planar.yaml
data_dir: data/pushes_v2
out_file: runs/push_planar.pt
completion_weights: models/completion.pt
init_weights: models/push.pt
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
