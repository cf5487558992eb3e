"""The generated Python classes of nav_stack_msgs import and survive serialization."""
import io
import unittest

from geometry_msgs.msg import Point
from nav_stack_msgs.msg import (CircleObstacle, CircleObstacleArray, ReflectorScan,
                                WheelSpeeds)


def round_trip(msg):
    buf = io.BytesIO()
    msg.serialize(buf)
    out = type(msg)()
    out.deserialize(buf.getvalue())
    return out


class RoundTripTest(unittest.TestCase):
    def test_reflector_scan(self):
        scan = ReflectorScan()
        scan.header.frame_id = 'nav200_link'
        scan.scan_time = 0.125
        scan.range = [1.5, 2.25, 7.0]
        scan.bearing = [0.1, 3.0, 6.2]
        scan.id = [3, -1, 7]
        out = round_trip(scan)
        self.assertEqual(out.header.frame_id, 'nav200_link')
        self.assertAlmostEqual(out.scan_time, 0.125, places=6)
        self.assertEqual(len(out.range), 3)
        for a, b in zip(out.range, scan.range):
            self.assertAlmostEqual(a, b, places=5)
        for a, b in zip(out.bearing, scan.bearing):
            self.assertAlmostEqual(a, b, places=5)
        self.assertEqual(list(out.id), [3, -1, 7])

    def test_circle_obstacle_array(self):
        array = CircleObstacleArray()
        array.header.frame_id = 'map'
        array.obstacles.append(CircleObstacle(center=Point(2.1, 3.45, 0.0), radius=0.2, id=7))
        out = round_trip(array)
        self.assertEqual(out.header.frame_id, 'map')
        self.assertEqual(len(out.obstacles), 1)
        self.assertEqual(out.obstacles[0].center.x, 2.1)
        self.assertEqual(out.obstacles[0].radius, 0.2)
        self.assertEqual(out.obstacles[0].id, 7)

    def test_wheel_speeds(self):
        out = round_trip(WheelSpeeds(left=-0.25, right=0.5))
        self.assertEqual(out.left, -0.25)
        self.assertEqual(out.right, 0.5)

    def test_wrong_type_fails_to_serialize(self):
        # genpy checks types at serialization: a string where a float64 belongs fails.
        with self.assertRaises(Exception):
            round_trip(WheelSpeeds(left='fast', right=0.5))


if __name__ == '__main__':
    unittest.main()
