"""Fixed-function lowering: D3D9 pass states (on top of the device state) to typed render/sampler state and
IR programs."""

from .device import DEFAULT_DEVICE, DeviceState, lower_passes, lower_technique
from .lower import lower_pass

__all__ = ["DEFAULT_DEVICE", "DeviceState", "lower_pass", "lower_passes", "lower_technique"]
