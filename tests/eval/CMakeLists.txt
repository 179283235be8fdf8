# Tests of eval/ are added with its targets.
