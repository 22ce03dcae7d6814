# tests of src/app: see the files beside this one
