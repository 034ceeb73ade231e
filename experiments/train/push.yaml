# The third v_a, the base of the shipped one: models/push.pt is this v_a fine-tuned by
# push_finetune.yaml, then push_finetune2.yaml (commit cd5aeae shipped it as it is). The push
# dataset, at the station's 4 ms plant step, in scenes apart from every evaluation and
# map-training seed: 800 pushes in 18 min on 2 cores, extended to 2000 by a second run of
# the same command with --scenes 2000 (another 27 min, the same seeds 5000000 + i), none
# skipped:
#   msdm generate pushes --scenes 2000 --seed 5000000 --out data/pushes_v2 --workers 2
# then (the pre-push beliefs were those of the v_o shipped then, three before today's; 1600
# training and 400 validation pushes):
#   OMP_NUM_THREADS=2 msdm train push --data data/pushes_v2 --out models/push_v3.pt \
#       --config experiments/train/push.yaml
data_dir: data/pushes_v2
out_file: models/push_v3.pt
completion_weights: models/completion.pt
epochs: 80
max_minutes: 60
anneal_epochs: 6
validate_every: 3
base_channels: 16
levels: 3
batch_size: 8
lr: 0.003
changed_weight: 5.0
progress: false
val_fraction: 0.2
