# v_a fine-tuned on the beliefs of the fine-tuned v_o (experiments/train/completion_finetune.yaml):
# the weights of experiments/train/push.yaml, then 10 minutes at a third of the learning rate
# and the full KL weight, on the same pushes.
#   OMP_NUM_THREADS=2 msdm train push --data data/pushes --out models/push_ft.pt   # then renamed to models/push.pt --config experiments/train/push_finetune.yaml
data_dir: data/pushes
init_weights: models/push.pt
completion_weights: models/completion.pt
epochs: 30
max_minutes: 10
base_channels: 16
levels: 3
batch_size: 8
lr: 0.001
anneal_epochs: 0
changed_weight: 5.0
progress: false
val_fraction: 0.2
