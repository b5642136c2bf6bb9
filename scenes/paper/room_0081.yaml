format: pipetool/scene-1
name: room_0081
cell: 0.1
room: [5.4, 9.7, 3.5]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.5, 0.5, 3.5]
- kind: column
  min: [0.0, 9.2, 0.0]
  max: [0.5, 9.7, 3.5]
- kind: column
  min: [0.0, 4.9, 0.0]
  max: [0.5, 5.4, 3.5]
- kind: column
  min: [4.9, 0.0, 0.0]
  max: [5.4, 0.5, 3.5]
- kind: column
  min: [4.9, 9.2, 0.0]
  max: [5.4, 9.7, 3.5]
- kind: column
  min: [4.9, 4.9, 0.0]
  max: [5.4, 5.4, 3.5]
- kind: beam
  min: [0.0, 0.0, 2.7]
  max: [5.4, 0.4, 3.5]
  role: main
- kind: beam
  min: [0.0, 9.3, 2.7]
  max: [5.4, 9.7, 3.5]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.7]
  max: [0.4, 9.7, 3.5]
  role: main
- kind: beam
  min: [5.0, 0.0, 2.7]
  max: [5.4, 9.7, 3.5]
  role: main
- kind: beam
  min: [0.0, 4.9, 2.7]
  max: [5.4, 5.3, 3.5]
  role: main
- kind: beam
  min: [0.0, 2.7, 3.2]
  max: [5.4, 3.0, 3.5]
  role: secondary
- kind: beam
  min: [0.0, 5.0, 3.2]
  max: [5.4, 5.3, 3.5]
  role: secondary
- kind: beam
  min: [0.0, 7.5, 3.2]
  max: [5.4, 7.8, 3.5]
  role: secondary
pipes:
- id: p1
  start: [2.75, 0.0, 1.55]
  end: [1.25, 9.7, 0.95]
  diameter: 0.1
