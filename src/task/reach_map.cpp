// The reachability map (being written: issue 14).
