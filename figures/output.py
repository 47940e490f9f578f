"""Writing a figure as PNG and PDF, the same bytes on every run (no dates or versions in
the files' metadata): shared by the scripts of figures/."""

from __future__ import annotations

from pathlib import Path

import matplotlib.pyplot as plt


def save(fig, stem: Path, dpi: int = 150) -> None:
    """``fig`` laid out, written to stem.png and stem.pdf, and closed."""
    fig.tight_layout()
    fig.savefig(stem.with_suffix(".png"), dpi=dpi, metadata={"Software": None})
    fig.savefig(stem.with_suffix(".pdf"), metadata={"CreationDate": None, "ModDate": None,
                                                    "Producer": None, "Creator": None})
    plt.close(fig)
