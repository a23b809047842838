format: jb-book
root: intro
parts:
  - caption: The study
    chapters:
      - file: 01-geometry
  - caption: Back matter
    chapters:
      - file: references
