# The realistic detector (`--detector-model realistic`, or `model: realistic` in a scene's
# detector: section; docs/simulator.md, "The realistic detector"): the jitter model with
# the detection statistics FastestDet has on the simulator's renders, boxes without masks.
# Measured (not tuned) by `activemap detector-stats` on 420 frames of assets/scenes/paper,
# default.yaml and assets/scenes/household (see assets/detector/fastestdet_calibrated.yaml);
# class-agnostic: whether FastestDet finds an object and how well its box fits it.
# Two values are choices, not measurements, and say so:
#   - confusion_rate 0.2 among the scene's own look-alikes (the scene's confusions): COCO
#     has no box, block, can, jar or toy, so most of FastestDet's "confusions" here are
#     missing names; among the names it has, it is wrong on 19 % of books and 52 % of cups.
#   - false positives at the rate of those with a scene class name (0.10 per image, with
#     the class map cup/bottle/bowl/book); without a map they are mostly the whole desk.
# The scene's seed and `enabled` are kept.
detector:
  model: jitter
  masks: false
  jitter_px: [0, 15.5]
  miss_rate: 0.406
  small_px: 50
  miss_rate_small: 0.806
  miss_rate_truncated: 0.726
  confusion_rate: 0.2
  score: [0.678, 0.091]
  min_pixels: 912
  false_positives_per_image: 0.1
  false_positive_size_px: [67, 235]
  false_positive_score: [0.616, 0.051]
