// The 4-lane batch kernel (being written: issue 14).
