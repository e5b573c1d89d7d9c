# runtime/: not yet built (see runtime/README.md)
