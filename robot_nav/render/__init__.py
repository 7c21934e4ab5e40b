"""Pictures of plans (PNG) and, in the simulator, off-screen videos of runs.

``video`` (settings, the sweep recipe, starting off-screen rendering), ``recording`` (the
recorder and its cameras), ``overlays`` (what is drawn over the scene), ``encoding`` (the
MP4 and the still), ``plan_image`` and ``map_view`` (pictures of plans and maps).
"""
