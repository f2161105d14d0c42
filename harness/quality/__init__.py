"""Quality of an assignment: which known mistakes its scenes catch (validate), mutation analysis
and the probes that show what a scene change would catch, and diagnosis accuracy."""
