format: pipetool/scene-1
name: room_0062
cell: 0.1
room: [9.2, 5.0, 3.4]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.7, 0.7, 3.4]
- kind: column
  min: [0.0, 4.3, 0.0]
  max: [0.7, 5.0, 3.4]
- kind: column
  min: [8.5, 0.0, 0.0]
  max: [9.2, 0.7, 3.4]
- kind: column
  min: [8.5, 4.3, 0.0]
  max: [9.2, 5.0, 3.4]
- kind: column
  min: [4.6, 0.0, 0.0]
  max: [5.3, 0.7, 3.4]
- kind: column
  min: [4.6, 4.3, 0.0]
  max: [5.3, 5.0, 3.4]
- kind: beam
  min: [0.0, 0.0, 2.7]
  max: [9.2, 0.4, 3.4]
  role: main
- kind: beam
  min: [0.0, 4.6, 2.7]
  max: [9.2, 5.0, 3.4]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.7]
  max: [0.4, 5.0, 3.4]
  role: main
- kind: beam
  min: [8.8, 0.0, 2.7]
  max: [9.2, 5.0, 3.4]
  role: main
- kind: beam
  min: [4.7, 0.0, 2.7]
  max: [5.1, 5.0, 3.4]
  role: main
- kind: beam
  min: [0.0, 2.1, 3.1]
  max: [9.2, 2.3, 3.4]
  role: secondary
pipes:
- id: p1
  start: [9.2, 3.85, 1.75]
  end: [0.0, 3.15, 1.95]
  diameter: 0.1
