# stubs: filled in later
