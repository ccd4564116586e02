# Publishes the web app on GitHub Pages at every push to main (Settings → Pages → branch
# gh-pages). Any static host works the same way: `trunk build --release --public-url /PATH/`
# and copy dist/ there.
name: Pages
on:
  push:
    branches: [main]
  workflow_dispatch:
permissions:
  contents: write
jobs:
  pages:
    runs-on: ubuntu-latest
    steps:
      - uses: actions/checkout@v4
      - name: Tools (the pinned toolchain, trunk, wasm-bindgen-cli, wasm-opt)
        run: bash scripts/setup.sh --build
      - name: Build
        run: |
          source scripts/env.sh
          trunk build --release --public-url "/${GITHUB_REPOSITORY#*/}/"
      - uses: JamesIves/github-pages-deploy-action@v4
        with:
          folder: dist
          single-commit: true
