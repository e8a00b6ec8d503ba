"""Simulator settings that the papers do not give, set once here with their reasons.

Nothing here is tuned to make a result look like a paper's: each value is a
plausible order of magnitude for the hardware, chosen before any experiment
was run, and every experiment imports it from here.

* ``DATASET_NOISE``: the noise of the repeats that build the dataset
  (Xia et al. 2021, section 3.2: 10 repeats per pose). TakkTile barometric
  sensors resolve about 1 kPa and drift by a few kPa between grasps: 3 kPa.
  The ReFlex encoders resolve about 0.1 degree; the proximal encoder reads the
  joint through a flexure, so 0.3 degree. Between repeats the object is put
  back by hand: about 1 degree of rotation and 0.5 mm of position.
* ``SCENARIO2_NOISE``: the same, plus the paper's Scenario 2 uncertainty,
  an orientation error of up to +/- 20 degrees (section 3.3).
* ``BEAM_NOISE``: the soft gripper's FSRs on a 10-bit ADC: about 8 counts of
  noise; the gripper is re-placed on the angle tool between grasps (0.5
  degree, 0.5 mm).
"""

from __future__ import annotations

from .simulate import Noise

__all__ = ["BEAM_NOISE", "DATASET_NOISE", "SCENARIO2_NOISE"]

DATASET_NOISE = Noise(sensor_noise=3.0, encoder_noise=0.3, jitter_angle=1.0, jitter_position=0.5)

SCENARIO2_NOISE = Noise(
    orientation_error=20.0,
    sensor_noise=DATASET_NOISE.sensor_noise,
    encoder_noise=DATASET_NOISE.encoder_noise,
    jitter_angle=DATASET_NOISE.jitter_angle,
    jitter_position=DATASET_NOISE.jitter_position,
)

BEAM_NOISE = Noise(sensor_noise=8.0, jitter_angle=0.5, jitter_position=0.5)
