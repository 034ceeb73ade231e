# v_o fine-tuned on long sequences (models/completion.pt): the weights of
# experiments/train/completion.yaml, then sequences of 5-10 views only, at a third of the
# learning rate and the full KL weight. Held-out, v_o's false-positive occupied voxels
# grew with every view (0.05 -> 0.22 of the objects' volume from 1 to 10 views, the plain
# twin's stayed at 0.06): with l uniform in [1, 10], steps 8-10 are trained in 10-30 % of
# the sequences only.
#   OMP_NUM_THREADS=2 msdm train completion --data data/maps --out models/completion_ft.pt   # then renamed to models/completion.pt --config experiments/train/completion_finetune.yaml
init_weights: models/completion.pt
epochs: 8
max_minutes: 20
base_channels: 16
levels: 3
batch_size: 8
lr: 0.001
anneal_epochs: 0
min_views: 5
max_views: 10
progress: false
evidence_residual: log
