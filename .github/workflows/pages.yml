# Publish the JupyterLite site on GitHub Pages on every push to main.
# In the fork: Settings > Pages > Build and deployment > Source: "GitHub Actions".
# The site is built exactly as `make site` builds it locally: Pyodide loads from its CDN.
name: pages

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
        with:
          fetch-depth: 0   # each notebook's publication time is its last commit's (site/coursesite/versions.py)
      - uses: actions/setup-python@v5
        with:
          python-version: "3.11"
          cache: pip
          cache-dependency-path: |
            pyproject.toml
            .ci/constraints.txt
      - uses: actions/setup-node@v4   # npm fetches the Pyodide lock file (npm package "pyodide")
        with:
          node-version: "20"
      - name: Build the site
        run: make site
      - name: Check the build
        run: |
          test -f site/_output/index.html
          test -f site/_output/pypi/all.json
          test -z "$(find site/_output -name '*.map' -print -quit)"
      - name: Check the Pyodide lock against the CDN's
        run: .venv/bin/python site/check_cdn_lock.py site/_output
      - uses: actions/upload-pages-artifact@v3
        with:
          path: site/_output

  deploy:
    needs: build
    runs-on: ubuntu-latest
    environment:
      name: github-pages
      url: ${{ steps.deployment.outputs.page_url }}
    steps:
      - id: deployment
        uses: actions/deploy-pages@v4
