# The plain twin of the authors' world (models/authors/completion_plain.pt, Table I): the
# recipe of experiments/train/completion_plain.yaml on the maps of
# experiments/train/authors/completion.yaml (data/authors_maps), as many epochs as the
# evidential v_o's two stages (36 + 12):
#   OMP_NUM_THREADS=1 msdm train completion --plain --data data/authors_maps \
#       --out models/authors/completion_plain.pt \
#       --config experiments/train/authors/completion_plain.yaml
data_dir: data/authors_maps
out_file: models/authors/completion_plain.pt
epochs: 48
max_minutes: 90
base_channels: 16
levels: 3
batch_size: 8
lr: 0.003
progress: false
