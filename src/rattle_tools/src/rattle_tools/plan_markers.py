"""rviz markers of RATTLE's plans (ROS-free apart from the message types): every global plan (older
ones fainter), the current local plan, the tube (Z around the local plan's nominal positions) and
the goal with its tolerance."""
from geometry_msgs.msg import Point
from std_msgs.msg import ColorRGBA
from visualization_msgs.msg import Marker

FRAME = "world"
MAX_GLOBAL_PLANS = 10  # the newest this many global plans are drawn


def _marker(ns, mid, kind, stamp):
    m = Marker()
    m.header.frame_id = FRAME
    m.header.stamp = stamp
    m.ns, m.id, m.type, m.action = ns, mid, kind, Marker.ADD
    m.pose.orientation.w = 1.0
    return m


def _color(r, g, b, a):
    return ColorRGBA(r=r, g=g, b=b, a=a)


def plan_positions(plan):
    """The plan's positions [(x, y, z), ...] (6-D or 13-D states, row-major)."""
    dim = plan.state_dim
    return [tuple(plan.states[i * dim : i * dim + 3]) for i in range(len(plan.times))]


def global_plan_markers(plans, stamp):
    """LINE_STRIPs of the newest MAX_GLOBAL_PLANS global plans, the newest opaque, older ones fainter."""
    out = []
    newest = plans[-MAX_GLOBAL_PLANS:]
    for age, plan in enumerate(reversed(newest)):
        m = _marker("global_plans", len(newest) - 1 - age, Marker.LINE_STRIP, stamp)
        m.scale.x = 0.01
        m.color = _color(0.2, 0.4, 1.0, max(0.25, 1.0 - 0.25 * age))
        m.points = [Point(*p) for p in plan_positions(plan)]
        out.append(m)
    return out


def local_plan_markers(plan, tube, stamp):
    """The current local plan (LINE_STRIP + node spheres) and, with a tube, the Z box (position part)
    around every node of it: where the tube MPC keeps the robot's centre."""
    out = []
    points = [Point(*p) for p in plan_positions(plan)]
    line = _marker("local_plan", 0, Marker.LINE_STRIP, stamp)
    line.scale.x = 0.008
    line.color = _color(0.1, 0.8, 0.2, 1.0)
    line.points = points
    nodes = _marker("local_plan", 1, Marker.SPHERE_LIST, stamp)
    nodes.scale.x = nodes.scale.y = nodes.scale.z = 0.015
    nodes.color = _color(0.1, 0.8, 0.2, 1.0)
    nodes.points = points
    out += [line, nodes]
    if tube is not None:
        box = _marker("tube", 0, Marker.CUBE_LIST, stamp)
        # Z's position half-widths; drawn at least 2 mm wide so a learned (sub-mm) tube stays visible.
        box.scale.x, box.scale.y, box.scale.z = (max(2.0 * tube.z_max[i], 0.002) for i in range(3))
        box.color = _color(1.0, 0.6, 0.0, 0.35)
        box.points = points
        out.append(box)
    return out


def goal_markers(goal, stamp):
    """The goal position with its tolerance sphere, and an arrow along the goal attitude's x axis."""
    x, y, z = goal["position"]
    sphere = _marker("goal", 0, Marker.SPHERE, stamp)
    sphere.pose.position = Point(x, y, z)
    d = 2.0 * goal["tolerance"]
    sphere.scale.x = sphere.scale.y = sphere.scale.z = d
    sphere.color = _color(1.0, 0.1, 0.6, 0.3)
    arrow = _marker("goal", 1, Marker.ARROW, stamp)
    arrow.pose.position = Point(x, y, z)
    qx, qy, qz, qw = goal["orientation"]
    arrow.pose.orientation.x, arrow.pose.orientation.y = qx, qy
    arrow.pose.orientation.z, arrow.pose.orientation.w = qz, qw
    arrow.scale.x, arrow.scale.y, arrow.scale.z = 0.25, 0.02, 0.02
    arrow.color = _color(1.0, 0.1, 0.6, 1.0)
    return [sphere, arrow]
