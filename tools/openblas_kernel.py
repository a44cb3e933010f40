"""Print the OpenBLAS kernel numpy uses in this environment (for make nbval-portable)."""

import numpy  # noqa: F401  (loads OpenBLAS, so threadpoolctl sees it)
from threadpoolctl import threadpool_info

print(", ".join(f"{i['internal_api']} {i.get('architecture')}" for i in threadpool_info()) or "unknown")
