"""The PointRooms family as a plug-in module: importing it registers the family (``--plugin``)."""

from tests.families.pointrooms import register

register()
