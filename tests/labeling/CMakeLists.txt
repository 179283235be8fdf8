# Tests of labeling/ are added with its targets.
