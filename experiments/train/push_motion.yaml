# v_a with a learned motion field (push_net's learned_motion): the shipped v_a
# (models/push.pt) with two more head channels, trained on the true motion of the pushed
# objects (object_motion) beside the evidential losses; the recipe of the shipped stage
# otherwise (experiments/train/push_finetune2.yaml):
#   OMP_NUM_THREADS=2 msdm train push --data data/pushes_v2 --out models/push_motion.pt \
#       --config experiments/train/push_motion.yaml
data_dir: data/pushes_v2
out_file: models/push_motion.pt
completion_weights: models/completion.pt
init_weights: models/push.pt
epochs: 6
max_minutes: 0
anneal_epochs: 0
max_kl_weight: 0.3333333
validate_every: 2
base_channels: 16
levels: 3
batch_size: 8
lr: 0.0005
changed_weight: 5.0
learned_motion: true
motion_weight: 0.2
progress: false
val_fraction: 0.2
