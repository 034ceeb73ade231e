# The plain twin of the authors' world (models/authors/completion_plain.pt, Table I): the
# recipe of experiments/train/completion_plain.yaml on the maps of
# experiments/train/authors/completion.yaml (data/authors_maps), 45 min on one thread beside
# the push data generation of experiments/train/authors/push.yaml:
#   OMP_NUM_THREADS=1 msdm train completion --plain --data data/authors_maps \
#       --out models/authors/completion_plain.pt \
#       --config experiments/train/authors/completion_plain.yaml
data_dir: data/authors_maps
out_file: models/authors/completion_plain.pt
epochs: 60
max_minutes: 45
base_channels: 16
levels: 3
batch_size: 8
lr: 0.003
progress: false
