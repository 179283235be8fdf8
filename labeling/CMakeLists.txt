# labeling/: see README.md for what lands here; targets are added as their issues arrive.
