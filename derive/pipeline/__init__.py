"""The run: scenes (what a figure needs), the content cache, derive -> emit -> commit."""
