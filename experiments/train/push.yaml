# v_a (models/push.pt). The push dataset, at the station's 4 ms plant step, in scenes apart
# from every evaluation and map-training seed (18 min on 2 cores, 800 pushes, none skipped):
#   msdm generate pushes --scenes 800 --seed 5000000 --out data/pushes_v2 --workers 2
# then (34 min, 25 epochs; the pre-push beliefs are the shipped v_o's):
#   OMP_NUM_THREADS=2 msdm train push --data data/pushes_v2 --out models/push_v2.pt --config experiments/train/push.yaml
# and the weights renamed to models/push.pt (the card's weights_file with them). A second
# stage of 10 min at lr 0.001 and the full KL weight gave 0.594 against 0.596 held-out and
# was not kept.
data_dir: data/pushes_v2
out_file: models/push_v2.pt
completion_weights: models/completion.pt
epochs: 80
max_minutes: 34
base_channels: 16
levels: 3
batch_size: 8
lr: 0.003
changed_weight: 5.0
progress: false
val_fraction: 0.2
