<world>
    <window width="0" height="512.5"/>
    <camera>
        <positon x="1" y="1" z="1"/>
        <lookAt x="0" y="nan" z="0"/>
        <up x="0" y="0" z="0"/>
    </camera>
    <group>
        <transform>
            <rotate ange="45" x="0" y="1" z="0"/>
            <translate time="4"><point x="0" y="0" z="0"/></translate>
        </transform>
        <models>
            <model file="../escape.3d"/>
            <model file="/absolute.3d"/>
            <model file="missing.3d"/>
        </models>
        <modls/>
    </group>
</world>
