# v_o fine-tuned with a tenth of the semantic KL weight (models/completion.pt): the weights of
# experiments/train/completion_finetune.yaml (with their semantic evidence scale 2.5), then
# 5 more epochs (the 16 min limit) of 5-10-view sequences, the semantic loss's KL term on
# misleading evidence at 0.1 of the occupancy loss's. With the full weight the semantic head
# could only say "probably background, maybe class c" by holding every class's evidence down:
# on 20 of v_o's validation scenes after 5 views, its columns with p_c < 0.1 held class c 0.61 % of the time (the
# plain twin's 0.33 %), and its columns with p_c in [0.1, 0.2) 50 % of the time (the plain
# twin's 24 %). No evidence scale fixed that, not even separate ones for background and the
# objects: semantic mECE 0.0102 at best, against the plain twin's 0.0104 on 40 validation
# scenes (both from experiments/semantic_reliability.py).
#   OMP_NUM_THREADS=2 msdm train completion --data data/maps --out models/completion_semkl.pt \
#       --config experiments/train/completion_semantic.yaml
# then the semantic evidence scale refitted (1.5) and the weights renamed to models/completion.pt:
#   python experiments/fit_semantic_scale.py --weights models/completion_semkl.pt \
#       --out models/completion.pt --scales 1,1.25,1.5,2,2.5,3
init_weights: models/completion.pt
data_dir: data/maps
out_file: models/completion_semkl.pt
epochs: 6
max_minutes: 16
base_channels: 16
levels: 3
batch_size: 8
lr: 0.001
anneal_epochs: 0
min_views: 5
max_views: 10
progress: false
evidence_residual: log
semantic_kl_weight: 0.1
