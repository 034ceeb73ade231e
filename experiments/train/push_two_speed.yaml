# The shipped v_a: the v_a before it (models/push.pt of commit 36adec8, itself the planar
# fine-tune of experiments/train/push_planar.yaml) fine-tuned for one epoch over the two-speed
# rollout (docs/research/pushes.md, "The rollout pushes at the executed push's speed") on the
# 1 500 pushes of data/pushes_train3 (1 200 training, 300 validation), at the shipped
# fine-tune's learning rate and KL weight, 20 min beside a push generation run:
#   OMP_NUM_THREADS=1 msdm generate pushes --scenes 1500 --seed 10000000 \
#       --out data/pushes_train3 --workers 2
#   OMP_NUM_THREADS=2 msdm train push --data data/pushes_train3 --out runs/push_two_speed.pt \
#       --config experiments/train/push_two_speed.yaml
# then runs/push_two_speed.pt and its card copied to models/push.pt and push.json (the card's
# weights_file renamed). init_weights is the earlier v_a:
#   git show 36adec8:models/push.pt > runs/push_36adec8.pt
#   git show 36adec8:models/push.json > runs/push_36adec8.json
data_dir: data/pushes_train3
out_file: runs/push_two_speed.pt
completion_weights: models/completion.pt
init_weights: runs/push_36adec8.pt
prior: planar
epochs: 1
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
