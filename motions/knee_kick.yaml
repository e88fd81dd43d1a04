# The paper's Fig. 9: a front snap kick with the lead (right) leg from a right-lead fighting stance
# (hips turned 30 degrees to the left, knees bent, fists up in a guard). k = 1.5, 24 fps, frames
# 1-31 (1.3 s). Weight shifts onto the rear leg (frames 1-5), the kicking knee chambers high toward
# the chest (hip flexion 118, knee 138, frame 11), the leg snaps up and out to full extension at
# head height while the trunk leans back over the support leg and the pelvis tucks (frames 15-21),
# re-chambers (24) and sets the foot back down in the stance (28-31). The guard stays up throughout;
# the lead arm opens a little for balance during the extension. The feet were solved to stay flat
# on the floor where they stand (the support foot never moves). Timing after a CMU kicking capture
# (subject 143, trial 24): chamber and extension take about a third of a second each.
muscletrace: 1
name: knee_kick
fps: 24
frames: 1-31
interpolation: smooth
body:
  model: default
  k: 1.5
keys:
  # fighting stance, right lead, guard up
  - frame: 1
    pose:
      root: {translation: [0.000, -0.070, 0.000], rotation: [0, 30, 0]}
      lumbar: {flexion: 6, lateral: 0, rotation: -6}
      thorax: {flexion: 4, rotation: -6}
      neck: {flexion: 4, rotation: -14}
      head: {flexion: 6, rotation: -10}
      clavicle_r: {elevation: 5, protraction: 10}
      clavicle_l: {elevation: 5, protraction: 10}
      shoulder_r: {flexion: 55, abduction: 12, rotation: 25}
      shoulder_l: {flexion: 45, abduction: 18, rotation: 35}
      elbow_r: {flexion: 95, pronation: 40}
      elbow_l: {flexion: 120, pronation: 40}
      wrist_r: {flexion: 5, grip: 1}
      wrist_l: {flexion: 5, grip: 1}
      hip_r: {flexion: 28, abduction: 16, rotation: -19.9}
      hip_l: {flexion: 10, abduction: 15.3, rotation: -12.2}
      knee_r: {flexion: 36.8}
      knee_l: {flexion: 35.8}
      ankle_r: {dorsiflexion: 5.1, inversion: 3.9}
      ankle_l: {dorsiflexion: 22.5, inversion: 12.6}
  # in-between keys of the planted legs only (solved so the feet stay put)
  - frame: 3
    pose:
      hip_r: {flexion: 27.2, abduction: 17, rotation: -18.2}
      hip_l: {flexion: 11.7, abduction: 13.4, rotation: -13.1}
      knee_r: {flexion: 32.8}
      knee_l: {flexion: 39.1}
      ankle_r: {dorsiflexion: 1, inversion: 5.7}
      ankle_l: {dorsiflexion: 23.8, inversion: 9.9}
  # weight onto the rear (left) leg
  - frame: 5
    pose:
      root: {translation: [0.035, -0.070, -0.050], rotation: [-2, 28, 0]}
      lumbar: {flexion: 3, lateral: 0, rotation: -6}
      thorax: {flexion: 4, rotation: -6}
      neck: {flexion: 4, rotation: -14}
      head: {flexion: 6, rotation: -10}
      clavicle_r: {elevation: 5, protraction: 10}
      clavicle_l: {elevation: 5, protraction: 10}
      shoulder_r: {flexion: 55, abduction: 12, rotation: 25}
      shoulder_l: {flexion: 45, abduction: 18, rotation: 35}
      elbow_r: {flexion: 95, pronation: 40}
      elbow_l: {flexion: 120, pronation: 40}
      wrist_r: {flexion: 5, grip: 1}
      wrist_l: {flexion: 5, grip: 1}
      hip_r: {flexion: 25.5, abduction: 17.3, rotation: -16.8}
      hip_l: {flexion: 11.1, abduction: 12.3, rotation: -14.4}
      knee_r: {flexion: 29.8}
      knee_l: {flexion: 40.5}
      ankle_r: {dorsiflexion: -1.7, inversion: 6.8}
      ankle_l: {dorsiflexion: 24.5, inversion: 8.3}
  - frame: 8
    pose:
      hip_l: {flexion: 2.5, abduction: 10.9, rotation: -17.3}
      knee_l: {flexion: 34.2}
      ankle_l: {dorsiflexion: 22, inversion: 7.4}
  # chamber: knee high toward the chest
  - frame: 11
    pose:
      root: {translation: [0.050, -0.035, -0.060], rotation: [-12, 24, 0]}
      lumbar: {flexion: -4, lateral: 4, rotation: -4}
      thorax: {flexion: 0, rotation: -4}
      neck: {flexion: 12, rotation: -14}
      head: {flexion: 10, rotation: -10}
      clavicle_r: {elevation: 5, protraction: 10}
      clavicle_l: {elevation: 5, protraction: 10}
      shoulder_r: {flexion: 50, abduction: 20, rotation: 30}
      shoulder_l: {flexion: 55, abduction: 15, rotation: 35}
      elbow_r: {flexion: 105, pronation: 40}
      elbow_l: {flexion: 125, pronation: 40}
      wrist_r: {flexion: 5, grip: 1}
      wrist_l: {flexion: 5, grip: 1}
      hip_r: {flexion: 118, abduction: 6, rotation: 0}
      hip_l: {flexion: -8.3, abduction: 9, rotation: -20.3}
      knee_r: {flexion: 138}
      knee_l: {flexion: 24}
      ankle_r: {dorsiflexion: -30, inversion: 0}
      ankle_l: {dorsiflexion: 17.4, inversion: 7.1}
  - frame: 13
    pose:
      hip_l: {flexion: -11.6, abduction: 8.7, rotation: -21.5}
      knee_l: {flexion: 21.4}
      ankle_l: {dorsiflexion: 16.4, inversion: 7.3}
  # driving up and out
  - frame: 15
    pose:
      root: {translation: [0.050, -0.030, -0.050], rotation: [-15, 22, 0]}
      lumbar: {flexion: -8, lateral: 5, rotation: -3}
      thorax: {flexion: -3, rotation: -4}
      neck: {flexion: 16, rotation: -14}
      head: {flexion: 12, rotation: -10}
      clavicle_r: {elevation: 5, protraction: 10}
      clavicle_l: {elevation: 5, protraction: 10}
      shoulder_r: {flexion: 45, abduction: 25, rotation: 30}
      shoulder_l: {flexion: 55, abduction: 15, rotation: 35}
      elbow_r: {flexion: 110, pronation: 40}
      elbow_l: {flexion: 125, pronation: 40}
      wrist_r: {flexion: 5, grip: 1}
      wrist_l: {flexion: 5, grip: 1}
      hip_r: {flexion: 115, abduction: 5, rotation: 0}
      hip_l: {flexion: -15.2, abduction: 8.3, rotation: -22.8}
      knee_r: {flexion: 85}
      knee_l: {flexion: 18.4}
      ankle_r: {dorsiflexion: -38, inversion: 0}
      ankle_l: {dorsiflexion: 15.3, inversion: 7.7}
  - frame: 16
    pose:
      hip_l: {flexion: -18.5, abduction: 7.8, rotation: -23.9}
      knee_l: {flexion: 15.2}
      ankle_l: {dorsiflexion: 14.2, inversion: 8.1}
  # full extension, trunk leaning back
  - frame: 18
    pose:
      root: {translation: [0.050, -0.025, -0.030], rotation: [-18, 20, 0]}
      lumbar: {flexion: -12, lateral: 6, rotation: -2}
      thorax: {flexion: -6, rotation: -4}
      neck: {flexion: 22, rotation: -14}
      head: {flexion: 14, rotation: -10}
      clavicle_r: {elevation: 5, protraction: 10}
      clavicle_l: {elevation: 5, protraction: 10}
      shoulder_r: {flexion: 40, abduction: 30, rotation: 25}
      shoulder_l: {flexion: 55, abduction: 15, rotation: 35}
      elbow_r: {flexion: 115, pronation: 40}
      elbow_l: {flexion: 125, pronation: 40}
      wrist_r: {flexion: 5, grip: 1}
      wrist_l: {flexion: 5, grip: 1}
      hip_r: {flexion: 108, abduction: 4, rotation: 0}
      hip_l: {flexion: -25.2, abduction: 6.4, rotation: -25.7}
      knee_r: {flexion: 6}
      knee_l: {flexion: 7.1}
      ankle_r: {dorsiflexion: -42, inversion: 0}
      ankle_l: {dorsiflexion: 10.9, inversion: 8.9}
  - frame: 19
    pose:
      hip_l: {flexion: -25.2, abduction: 6.4, rotation: -25.7}
      knee_l: {flexion: 7.1}
      ankle_l: {dorsiflexion: 10.9, inversion: 8.9}
  # still extended, starting back
  - frame: 21
    pose:
      root: {translation: [0.050, -0.025, -0.030], rotation: [-18, 20, 0]}
      lumbar: {flexion: -12, lateral: 6, rotation: -2}
      thorax: {flexion: -6, rotation: -4}
      neck: {flexion: 22, rotation: -14}
      head: {flexion: 14, rotation: -10}
      clavicle_r: {elevation: 5, protraction: 10}
      clavicle_l: {elevation: 5, protraction: 10}
      shoulder_r: {flexion: 40, abduction: 30, rotation: 25}
      shoulder_l: {flexion: 55, abduction: 15, rotation: 35}
      elbow_r: {flexion: 115, pronation: 40}
      elbow_l: {flexion: 125, pronation: 40}
      wrist_r: {flexion: 5, grip: 1}
      wrist_l: {flexion: 5, grip: 1}
      hip_r: {flexion: 106, abduction: 4, rotation: 0}
      hip_l: {flexion: -25.2, abduction: 6.4, rotation: -25.7}
      knee_r: {flexion: 14}
      knee_l: {flexion: 7.1}
      ankle_r: {dorsiflexion: -42, inversion: 0}
      ankle_l: {dorsiflexion: 10.9, inversion: 8.9}
  - frame: 22
    pose:
      hip_l: {flexion: -21.5, abduction: 7.3, rotation: -24.6}
      knee_l: {flexion: 11.7}
      ankle_l: {dorsiflexion: 12.9, inversion: 8.6}
  # re-chamber
  - frame: 24
    pose:
      root: {translation: [0.050, -0.035, -0.050], rotation: [-12, 24, 0]}
      lumbar: {flexion: -5, lateral: 4, rotation: -4}
      thorax: {flexion: -1, rotation: -4}
      neck: {flexion: 12, rotation: -14}
      head: {flexion: 10, rotation: -10}
      clavicle_r: {elevation: 5, protraction: 10}
      clavicle_l: {elevation: 5, protraction: 10}
      shoulder_r: {flexion: 50, abduction: 20, rotation: 30}
      shoulder_l: {flexion: 55, abduction: 15, rotation: 35}
      elbow_r: {flexion: 105, pronation: 40}
      elbow_l: {flexion: 125, pronation: 40}
      wrist_r: {flexion: 5, grip: 1}
      wrist_l: {flexion: 5, grip: 1}
      hip_r: {flexion: 105, abduction: 6, rotation: 0}
      hip_l: {flexion: -9.4, abduction: 9.1, rotation: -20.4}
      knee_r: {flexion: 125}
      knee_l: {flexion: 22.9}
      ankle_r: {dorsiflexion: -25, inversion: 0}
      ankle_l: {dorsiflexion: 17.3, inversion: 7.6}
  - frame: 26
    pose:
      hip_l: {flexion: -1.8, abduction: 10.8, rotation: -17.6}
      knee_l: {flexion: 29.6}
      ankle_l: {dorsiflexion: 20.5, inversion: 8.4}
  # setting the foot down
  - frame: 28
    pose:
      root: {translation: [0.030, -0.060, -0.020], rotation: [-4, 28, 0]}
      lumbar: {flexion: 3, lateral: 0, rotation: -6}
      thorax: {flexion: 4, rotation: -6}
      neck: {flexion: 4, rotation: -14}
      head: {flexion: 6, rotation: -10}
      clavicle_r: {elevation: 5, protraction: 10}
      clavicle_l: {elevation: 5, protraction: 10}
      shoulder_r: {flexion: 55, abduction: 12, rotation: 25}
      shoulder_l: {flexion: 45, abduction: 18, rotation: 35}
      elbow_r: {flexion: 95, pronation: 40}
      elbow_l: {flexion: 120, pronation: 40}
      wrist_r: {flexion: 5, grip: 1}
      wrist_l: {flexion: 5, grip: 1}
      hip_r: {flexion: 27.6, abduction: 18, rotation: -15.8}
      hip_l: {flexion: 4.2, abduction: 12.8, rotation: -15.1}
      knee_r: {flexion: 45.7}
      knee_l: {flexion: 34}
      ankle_r: {dorsiflexion: 10.3, inversion: 6.3}
      ankle_l: {dorsiflexion: 22.6, inversion: 10}
  - frame: 29
    pose:
      hip_r: {flexion: 23.7, abduction: 16.2, rotation: -18.4}
      hip_l: {flexion: 6.4, abduction: 13.6, rotation: -14}
      knee_r: {flexion: 32.3}
      knee_l: {flexion: 35.1}
      ankle_r: {dorsiflexion: 2.3, inversion: 5.6}
      ankle_l: {dorsiflexion: 22.9, inversion: 10.8}
  # back in the stance
  - frame: 31
    pose:
      root: {translation: [0.000, -0.070, 0.000], rotation: [0, 30, 0]}
      lumbar: {flexion: 6, lateral: 0, rotation: -6}
      thorax: {flexion: 4, rotation: -6}
      neck: {flexion: 4, rotation: -14}
      head: {flexion: 6, rotation: -10}
      clavicle_r: {elevation: 5, protraction: 10}
      clavicle_l: {elevation: 5, protraction: 10}
      shoulder_r: {flexion: 55, abduction: 12, rotation: 25}
      shoulder_l: {flexion: 45, abduction: 18, rotation: 35}
      elbow_r: {flexion: 95, pronation: 40}
      elbow_l: {flexion: 120, pronation: 40}
      wrist_r: {flexion: 5, grip: 1}
      wrist_l: {flexion: 5, grip: 1}
      hip_r: {flexion: 28, abduction: 16, rotation: -19.9}
      hip_l: {flexion: 10, abduction: 15.3, rotation: -12.2}
      knee_r: {flexion: 36.8}
      knee_l: {flexion: 35.8}
      ankle_r: {dorsiflexion: 5.1, inversion: 3.9}
      ankle_l: {dorsiflexion: 22.5, inversion: 12.6}
