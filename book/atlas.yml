# The design atlas: one profile per design (the template below, page atlas-NAME), then the summary
# (page "atlas"), which reads the profiles' records.  Each design has a short name, one sentence
# saying what it is, its leg angles (degrees) and platform edge; optionally a bibliography key
# (`reference`) and `rotated_from`, a design listed before it whose base it turns (the profile then
# checks that the two are the same robot).  Adding a design executes its profile and the summary only.
# See ppps/book/plan.py (load_atlas, atlas_runs).
profile_template: notebooks/05-layout.ipynb
seed: 2018
summary:
  template: notebooks/06-atlas.ipynb
  parameters:
    map_step_deg: 5
designs:
- name: delta
  description: The paper's Delta-shaped base, legs at 0, 120 and −120 degrees with a platform of edge 1.
  leg_angles_deg: [0, 120, -120]
  edge: 1
  reference: chablat2018selfmotion
- name: u-shaped
  description: A U-shaped base, legs at 0, 90 and −90 degrees; this study's reading of the U-shaped base of Chablat, Baron and Jha, whose geometry the study could not check against that paper.
  leg_angles_deg: [0, 90, -90]
  edge: 1
  reference: chablat2017ushaped
- name: t-like
  description: A T-like base, legs at 0, 90 and 180 degrees, two of them on one line.
  leg_angles_deg: [0, 90, 180]
  edge: 1
- name: rotated-delta
  description: The Delta base turned by 15 degrees as a whole, legs at 15, 135 and −105 degrees; the same robot in another base frame.
  leg_angles_deg: [15, 135, -105]
  edge: 1
  rotated_from: delta
- name: skew-100-130
  description: A skew layout, legs at 0, 100 and −130 degrees.
  leg_angles_deg: [0, 100, -130]
  edge: 1
- name: skew-75-150
  description: A skew layout, legs at 0, 75 and −150 degrees.
  leg_angles_deg: [0, 75, -150]
  edge: 1
- name: delta-edge2
  description: The Delta base with a platform twice as large, edge 2.
  leg_angles_deg: [0, 120, -120]
  edge: 2
- name: skew-100-130-edge15
  description: The layout at 0, 100 and −130 degrees with a platform of edge 1.5.
  leg_angles_deg: [0, 100, -130]
  edge: 1.5
