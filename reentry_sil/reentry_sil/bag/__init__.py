"""The bag layer: rosbag2-compatible (ROS 2 Jazzy, MCAP storage) logs written without ROS.

- ``BagWriter``: ``metadata.yaml`` + one chunked, compressed ``.mcap`` written by the ``mcap``
  package's ``Writer`` (profile ``ros2``, ``ros2msg`` schemas, ``cdr`` channels with
  ``offered_qos_profiles`` and ``topic_type_hash``, Statistics, chunk and message indexes, the
  ``rosbag2`` metadata record, the run info as the ``reentry_sil`` metadata record,
  scenario/parameter files as attachments).
- ``read_messages``, ``bag_info`` / ``format_bag_info``, ``export_csv``: tools, also for bags
  left by a killed run (read up to the last complete chunk).
- ``recover``: rewrite such a bag with a summary, for readers that need one.

See ``docs/logging.md``.
"""
from .csv_export import export_csv, flatten
from .info import bag_info, format_bag_info
from .reader import BagError, BagMessage, read_messages, recover, scan_mcap
from .schema import BEST_EFFORT_QOS, DEFAULT_QOS, QosProfile, msgdef, type_hash
from .writer import BagWriter

__all__ = ["BagWriter", "QosProfile", "DEFAULT_QOS", "BEST_EFFORT_QOS", "msgdef", "type_hash",
           "read_messages", "BagMessage", "BagError", "bag_info", "format_bag_info",
           "export_csv", "flatten", "recover", "scan_mcap"]
