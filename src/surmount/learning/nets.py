"""Network pieces for SB3 policies (``policy_kwargs``); importable by name, as SB3 pickles them."""

from __future__ import annotations

import torch
import torch.nn.functional as F
from torch import nn


class LayerNormReLU(nn.Module):
    """ReLU after a layer normalisation without learned scale or shift.

    SB3's ``activation_fn`` is a class it builds without arguments, so the normalisation cannot
    know the layer's width in advance; ``F.layer_norm`` over the last dimension needs none.
    """

    def forward(self, x: torch.Tensor) -> torch.Tensor:
        return F.relu(F.layer_norm(x, x.shape[-1:]))
