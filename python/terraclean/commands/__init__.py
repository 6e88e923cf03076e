"""The commands of ``python -m terraclean`` that are written in Python."""
