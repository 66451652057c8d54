<?xml version="1.0" encoding="UTF-8"?>
<!-- timed rotations and Catmull-Rom loops, nested groups -->
<world>
    <camera>
        <position x="0" y="10" z="20"/>
        <lookAt x="0" y="0" z="0"/>
    </camera>
    <group>
        <transform>
            <rotate time="10" x="0" y="1" z="0"/>
            <scale x="2" y="2" z="2"/>
        </transform>
        <models>
            <model file="sphere.3d"/>
        </models>
        <group>
            <transform>
                <translate time="8" align="True">
                    <point x="4" y="0" z="0"/>
                    <point x="0" y="1" z="4"/>
                    <point x="-4" y="0" z="0"/>
                    <point x="0" y="-1" z="-4"/>
                </translate>
                <rotate angle="23.5" x="1" y="0" z="0"/>
            </transform>
            <models>
                <model file="model.obj"/>
            </models>
            <group>
                <transform>
                    <translate x="1.5" y="+0" z="-2e-1"/>
                </transform>
                <models>
                    <model file="box.3d"/>
                </models>
            </group>
        </group>
    </group>
</world>
