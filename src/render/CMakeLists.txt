# The renderer (issue 3): not built yet.
