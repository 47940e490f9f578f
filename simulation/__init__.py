"""Vertex-model simulations that check the mean-field theory against real tilings."""
