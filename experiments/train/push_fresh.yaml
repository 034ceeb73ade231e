# A fine-tune of the shipped v_a (models/push.pt, the planar prior) on pushes generated with
# the current code from seeds no other push set uses (docs/research/pushes.md, "v_a on pushes of
# the current code"):
#   OMP_NUM_THREADS=1 msdm generate pushes --scenes 1500 --seed 10000000 \
#       --out data/pushes_train3 --workers 2
#   OMP_NUM_THREADS=2 msdm train push --data data/pushes_train3 --out runs/push_fresh.pt \
#       --config experiments/train/push_fresh.yaml
# at the shipped fine-tune's learning rate and KL weight (experiments/train/push_planar.yaml).
data_dir: data/pushes_train3
out_file: runs/push_fresh.pt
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
