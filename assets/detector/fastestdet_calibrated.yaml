# The jitter model fitted to FastestDet on the simulator's renders (docs/simulator.md,
# "Detector model"): paste this block as a scene file's detector: section. Made by
#   cd /work/wt-scenes/assets && activemap -q detector-stats --scenes <repo>/assets/scenes/paper \
#     --scenes <repo>/assets/scenes/default.yaml --scenes <scenes branch>/assets/scenes/household \
#     --views random --views-per-scene 24 --seed 1 --out OUT
# (420 frames of 15 scenes; OUT/detector.yaml). Confusions are COCO names: the scenes give no classes: map.
detector:
  model: jitter
  enabled: true
  jitter_px: [0, 15.5]
  miss_rate: 0.406
  small_px: 50
  miss_rate_small: 0.806
  miss_rate_truncated: 0.726
  confusion_rate: 0.811
  score: [0.678, 0.091]
  min_pixels: 912
  seed: 7
  false_positives_per_image: 0.857
  false_positive_size_px: [89, 620]
  false_positive_score: [0.641, 0.068]
  confusions:
    "block": ["cell phone", "book", "remote", "suitcase"]
    "book": ["chair", "hot dog", "cake", "diningtable"]
    "bottle": ["cup", "person", "traffic light", "banana"]
    "bowl": ["cake", "cell phone", "chair", "banana"]
    "box": ["book", "chair", "laptop", "cell phone"]
    "can": ["cup", "bottle", "person", "clock"]
    "cup": ["bottle", "bowl", "frisbee", "cake"]
    "jar": ["cup", "sports ball", "mouse", "bowl"]
    "mug": ["cup", "cell phone", "cake", "bowl"]
    "toy": ["cup", "traffic light", "person", "vase"]
