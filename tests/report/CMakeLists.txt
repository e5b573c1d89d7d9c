# The report browser test (headless Chromium) is registered here.
