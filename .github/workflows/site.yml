# The course website on GitHub Pages: built from the committed notebooks (nothing is executed)
# by `python3 course.py site`, then published. Ready to enable: in the repository's settings,
# Pages -> Build and deployment -> Source: "GitHub Actions". Not run by .ci/run.
name: site

on:
  push:
    branches: [main]
  workflow_dispatch:

permissions:
  contents: read
  pages: write
  id-token: write

concurrency:
  group: pages
  cancel-in-progress: false

jobs:
  build:
    runs-on: ubuntu-latest
    steps:
      - uses: actions/checkout@v4
      - uses: actions/setup-python@v5
        with:
          python-version: "3.11"   # the Python of constraints.txt's pins
      - uses: actions/setup-node@v4
        with:
          node-version: "20"       # npm ci in site/ (MathJax)
      - name: Build the site
        run: python3 course.py site
      - uses: actions/upload-pages-artifact@v3
        with:
          path: build/site

  deploy:
    needs: build
    runs-on: ubuntu-latest
    environment:
      name: github-pages
      url: ${{ steps.deployment.outputs.page_url }}
    steps:
      - id: deployment
        uses: actions/deploy-pages@v4
