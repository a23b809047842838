format: jb-book
root: intro
parts:
  - caption: The study
    chapters:
      - file: 01-geometry
      - file: 02-direct-kinematics
  - caption: Back matter
    chapters:
      - file: references
