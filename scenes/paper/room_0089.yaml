format: pipetool/scene-1
name: room_0089
cell: 0.1
room: [9.6, 9.6, 3.8]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.6, 0.6, 3.8]
- kind: column
  min: [0.0, 9.0, 0.0]
  max: [0.6, 9.6, 3.8]
- kind: column
  min: [0.0, 4.0, 0.0]
  max: [0.6, 4.6, 3.8]
- kind: column
  min: [9.0, 0.0, 0.0]
  max: [9.6, 0.6, 3.8]
- kind: column
  min: [9.0, 9.0, 0.0]
  max: [9.6, 9.6, 3.8]
- kind: column
  min: [9.0, 4.0, 0.0]
  max: [9.6, 4.6, 3.8]
- kind: column
  min: [4.8, 0.0, 0.0]
  max: [5.4, 0.6, 3.8]
- kind: column
  min: [4.8, 9.0, 0.0]
  max: [5.4, 9.6, 3.8]
- kind: beam
  min: [0.0, 0.0, 3.2]
  max: [9.6, 0.4, 3.8]
  role: main
- kind: beam
  min: [0.0, 9.2, 3.2]
  max: [9.6, 9.6, 3.8]
  role: main
- kind: beam
  min: [0.0, 0.0, 3.2]
  max: [0.4, 9.6, 3.8]
  role: main
- kind: beam
  min: [9.2, 0.0, 3.2]
  max: [9.6, 9.6, 3.8]
  role: main
- kind: beam
  min: [4.9, 0.0, 3.2]
  max: [5.3, 9.6, 3.8]
  role: main
- kind: beam
  min: [0.0, 4.1, 3.2]
  max: [9.6, 4.5, 3.8]
  role: main
- kind: beam
  min: [0.0, 2.6, 3.4]
  max: [9.6, 2.8, 3.8]
  role: secondary
- kind: beam
  min: [0.0, 5.7, 3.4]
  max: [9.6, 5.9, 3.8]
  role: secondary
pipes:
- id: p1
  start: [9.6, 1.35, 1.75]
  end: [0.0, 2.55, 1.75]
  diameter: 0.1
