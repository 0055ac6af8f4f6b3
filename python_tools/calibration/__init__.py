"""Calibration of the sensor model against the real detector (`harnessvln bench detector`).

One job per file:
- frames.py: deterministic observation views of a suite's worlds, rendered;
- matching.py: a detection against the segmentation ground truth (hit, confusion, structure
  false positive), per frame;
- measure.py: NanoDet and the sensor model on the same frames, counted the same way;
- fit.py: the `calibrated` profile (1-D bisections over the model's own draws) and writing it
  into perception_profiles.json;
- bench.py: the whole run behind the CLI (measure, fit, held-out check, table rows).
"""
