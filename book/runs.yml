# The run plan: each run executes a template notebook with papermill parameters.
# `python -m ppps.book` executes every run into book/<output>.ipynb, then builds the book.
runs:
  - template: notebooks/01-geometry.ipynb
    output: 01-geometry
    parameters:
      edge: 1
      leg_angles_deg: [0, 120, -120]
      design_name: paper
      seed: 2018
      n_random: 25
      check_pose: [0.2, -0.1, 0.3, 0.8, 0.0, 0.6, 0.0]
  - template: notebooks/02-direct-kinematics.ipynb
    output: 02-direct-kinematics
    parameters:
      edge: 1
      leg_angles_deg: [0, 120, -120]
      design_name: paper
      seed: 2018
      n_random: 40
      map_resolution: 200
      n_postures: 6
      animation_frames: 30
  - template: notebooks/03-parallel-singularities.ipynb
    output: 03-parallel-singularities
    parameters:
      edge: 1
      leg_angles_deg: [0, 120, -120]
      design_name: paper
      seed: 2018
      n_random: 25
      resolution: 60
  - template: notebooks/03-parallel-singularities.ipynb
    output: 03-parallel-singularities-legs90
    parameters:
      edge: 1
      leg_angles_deg: [0, 90, -90]
      design_name: legs90
      seed: 2018
      n_random: 25
      resolution: 60
  - template: notebooks/04-self-motion-orientations.ipynb
    output: 04-self-motion-orientations
    parameters:
      edge: 1
      leg_angles_deg: [0, 120, -120]
      design_name: paper
      seed: 2018
      n_random: 25
