format: jb-book
root: intro
parts:
  - caption: The study
    numbered: true
    chapters:
      - file: 01-geometry
      - file: 02-direct-kinematics
      - file: 03-parallel-singularities
        sections:
          - file: 03-parallel-singularities-legs90
      - file: 04-self-motion-orientations
  - caption: Results
    chapters:
      - file: verification
  - caption: Back matter
    chapters:
      - file: cite
      - file: reproducibility
      - file: references
