# The app: not built yet.
