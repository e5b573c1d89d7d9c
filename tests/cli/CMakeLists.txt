# CLI-level tests (golden runs of the vrpc binary) are added here.
