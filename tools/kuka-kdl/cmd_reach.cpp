// kuka-kdl reach (being written: issue 14).
