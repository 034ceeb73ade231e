# v_a (models/push.pt): msdm generate pushes --scenes 467 --out data/pushes (465 pushes; the
# first run asked for 600 and was stopped; samples whose objects were counted lost for lying
# within push_execution.CONTACT_SLACK of the interior were generated again), then
#   OMP_NUM_THREADS=1 msdm train push --data data/pushes --out models/push.pt --config experiments/train/push.yaml
# The shipped weights: 19 epochs in these 30 minutes, then the same command resumed with
# max_minutes: 4 for 3 more (22 epochs, 35 min; the card records the resumed session's config).
data_dir: data/pushes
out_file: models/push.pt
completion_weights: models/completion.pt
epochs: 80
max_minutes: 30
base_channels: 16
levels: 3
batch_size: 8
lr: 0.003
changed_weight: 5.0
progress: false
val_fraction: 0.2
