# tests of src/bench: see the files beside this one
