// The 2-lane batch kernel (being written: issue 14).
