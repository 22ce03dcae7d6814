# tests of src/render: see the files beside this one
