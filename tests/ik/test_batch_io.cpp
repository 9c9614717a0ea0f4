// Placeholder of the 0.8 work in progress (issue 24): filled before the merge.
