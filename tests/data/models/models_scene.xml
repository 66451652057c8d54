<!-- Your own models next to the course's primitives (tests/stage/test_models_golden.cpp, the
     README's "Your own models" picture): house.obj with its house.mtl (brick walls from
     textures/bricks.png through map_Kd, a shiny roof), tile.glb (a glTF binary whose node
     hierarchy stands a checker-textured tile up; the PNG is inside the file), and the generator's
     sphere.3d and box.3d with the XML's own colours. The models are made by make_assets.py and
     the generator; nothing here comes from elsewhere. -->
<world>
    <window width="384" height="216" />
    <camera>
        <position x="0" y="3.2" z="8.5" />
        <lookAt x="0" y="0.9" z="0" />
        <up x="0" y="1" z="0" />
        <projection fov="40" near="1" far="100" />
    </camera>
    <lights>
        <light type="directional" dirx="0.6" diry="1" dirz="0.8" />
        <light type="point" posx="-2" posy="4" posz="5" />
    </lights>
    <group>
        <group>
            <transform>
                <translate x="0" y="-0.05" z="0" />
                <scale x="10" y="0.1" z="4" />
            </transform>
            <models>
                <model file="box.3d">
                    <color>
                        <diffuse R="90" G="110" B="90" />
                        <ambient R="20" G="25" B="20" />
                    </color>
                </model>
            </models>
        </group>
        <group>
            <transform>
                <translate x="-2.6" y="0" z="0" />
                <rotate angle="35" x="0" y="1" z="0" />
            </transform>
            <models>
                <model file="house.obj" />
            </models>
        </group>
        <group>
            <transform>
                <translate x="0" y="0.8" z="0.5" />
                <scale x="0.8" y="0.8" z="0.8" />
            </transform>
            <models>
                <model file="sphere.3d">
                    <color>
                        <diffuse R="60" G="110" B="220" />
                        <ambient R="15" G="25" B="50" />
                        <specular R="255" G="255" B="255" />
                        <shininess value="60" />
                    </color>
                </model>
            </models>
        </group>
        <group>
            <transform>
                <translate x="2.6" y="0" z="0" />
                <rotate angle="-30" x="0" y="1" z="0" />
            </transform>
            <models>
                <model file="tile.glb" />
            </models>
        </group>
    </group>
</world>
